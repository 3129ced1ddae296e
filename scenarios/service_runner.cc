// DrawShifts and a shift's record: what each shift of a service scenario
// draws, how one runs in its process, and what it hands back.
#include "scenarios/service_runner.h"

#include <cmath>
#include <filesystem>

#include "common/demand.h"
#include "common/stopwatch.h"
#include "scenarios/draws.h"
#include "scenarios/record_json.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "trials/frame_saver.h"

namespace spatula::scenarios {
namespace {

nlohmann::json TaskJson(const trials::ServiceTask& t) {
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& [name, duration_s] : t.segments) segments.push_back({{"name", name}, {"duration_s", duration_s}});
  return {{"kind", trials::ServiceTaskKindName(t.kind)},
          {"burger", t.burger + 1},  // 1-based, as the scenario lists them and messages name them (b1)
          {"due_s", NumberOrNull(t.due_s)},
          {"decided_s", NumberOrNull(t.decided_s)},
          {"planning_s", NumberOrNull(t.planning_s)},
          {"plan_ready_s", NumberOrNull(t.plan_ready_s)},
          {"start_s", NumberOrNull(t.start_s)},
          {"lift_s", NumberOrNull(t.lift_s)},
          {"end_s", NumberOrNull(t.end_s)},
          {"planned_error_s", NumberOrNull(t.planned_error_s)},
          {"pending_bound_s", NumberOrNull(t.pending_bound_s)},
          {"iterations", t.iterations},
          {"warm_segments", t.warm_segments},
          {"planned", t.planned},
          {"success", t.success},
          {"message", t.message},
          {"collisions", t.collisions},
          {"approach_offset_m", t.approach_offset_m},
          {"approach_yaw_rad", t.approach_yaw_rad},
          {"approach_clearance_m", NumberOrNull(t.approach_clearance_m)},
          {"swept_clearance_m", NumberOrNull(t.swept_clearance_m)},
          {"approaches_tried", t.approaches_tried},
          {"land_offset", {t.land_offset_W.x(), t.land_offset_W.y()}},
          {"segments", segments}};
}

nlohmann::json BurgerJson(int index, const trials::ServiceBurgerResult& b) {
  return {{"burger", index + 1},  // 1-based
          {"at_s", NumberOrNull(b.at_s)},
          {"true_location", Vec3Json(b.true_location_W)},
          {"side1_s", NumberOrNull(b.side1_s)},
          {"side2_s", NumberOrNull(b.side2_s)},
          {"side1_error_s", NumberOrNull(b.side1_error_s)},
          {"side2_error_s", NumberOrNull(b.side2_error_s)},
          {"side1_start_s", NumberOrNull(b.side1_start_s)},
          {"side1_end_s", NumberOrNull(b.side1_end_s)},
          {"side2_start_s", NumberOrNull(b.side2_start_s)},
          {"side2_end_s", NumberOrNull(b.side2_end_s)},
          {"flipped", b.flipped},
          {"transferred", b.transferred},
          {"flip_message", b.flip_message},
          {"transfer_message", b.transfer_message},
          {"collisions", b.collisions}};
}

// What the shift drew: per patty and for the shift's world.
nlohmann::json DrawsJson(const trials::ServiceOptions& o) {
  nlohmann::json burgers = nlohmann::json::array();
  for (const trials::ServiceBurger& b : o.burgers) {
    burgers.push_back({{"at_s", b.at_s},
                       {"location", Vec3Json(b.location_W)},
                       {"offset_m", {b.placement_offset_W.x(), b.placement_offset_W.y()}},
                       {"mass_kg", NumberOrNull(b.mass_kg)},
                       {"diameter_m", NumberOrNull(b.diameter_m)}});
  }
  return {{"grill_height_offset_m", o.world.grill_height_offset_m},
          {"blade_friction", NumberOrNull(o.world.blade_friction)},
          {"grill_friction", NumberOrNull(o.world.grill_friction)},
          {"burger_thickness_m", NumberOrNull(o.world.burger_thickness_m)},
          {"burgers", burgers}};
}

// A task label such as "flip b2" as part of a file name.
std::string FileSafe(std::string label) {
  for (char& c : label) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  }
  return label;
}

}  // namespace

uint64_t ShiftSeed(const Scenario& s, int shift) { return UnitSeed(s.seed, ShiftKey(shift)); }

trials::ServiceOptions DrawShift(const Scenario& s, int shift) {
  SPATULA_DEMAND(s.behavior == Behavior::kService && shift >= 0 && shift < s.shifts);
  const PerturbSpec& q = s.perturb;
  trials::ServiceOptions o;
  o.seed = ShiftSeed(s, shift);
  o.cook_side1_s = s.cook_side1_s;
  o.cook_side2_s = s.cook_side2_s;
  o.tray_W = s.tray_W;
  // The shift's world: one grill, one blade, one cell.
  DrawStream draw(o.seed);
  o.world.grill_height_offset_m = draw.Within(q.grill_height_m);
  o.world.blade_friction = draw.In(q.blade_friction);
  o.world.grill_friction = draw.In(q.grill_friction);
  // The realism draw has a stream of its own (trials/realism.cc); the
  // patty thickness it draws is the shift's (ServiceBurger has none).
  const trials::RealismDraw realism = trials::DrawRealism(s.realism, o.seed);
  trials::AddToTruth(realism, &o.world);
  o.tracker.sensing = realism.sensing;
  o.camera_noise = realism.camera;
  // Each patty: a stream of its own, seeded by the shift and its index.
  for (size_t i = 0; i < s.burgers.size(); ++i) {
    DrawStream patty(SubSeed(o.seed, PattyKey(static_cast<int>(i))));
    trials::ServiceBurger b;
    b.at_s = s.burgers[i].at_s;
    b.location_W = s.burgers[i].location_W;
    b.placement_offset_W = patty.InDisc(q.position_m);
    b.mass_kg = patty.In(q.burger_mass_kg);
    b.diameter_m = patty.In(q.burger_diameter_m);
    o.burgers.push_back(b);
  }
  // What the robot is told and how it plans and judges: the scenario's.
  o.belief = TrialBelief(s, 0);
  o.planner = ScenarioPlannerOptions(s.planner);
  o.planner_kind = ScenarioPlannerKind(s.planner);
  o.judge.flip.landing_margin_m = s.landing_margin_m;
  return o;
}

std::vector<trials::ServiceOptions> DrawShifts(const Scenario& s) {
  std::vector<trials::ServiceOptions> out;
  if (s.behavior != Behavior::kService) return out;
  for (int shift = 0; shift < s.shifts; ++shift) out.push_back(DrawShift(s, shift));
  return out;
}

nlohmann::json ShiftRecord(const Scenario& s, int shift, const trials::ServiceOptions& o,
                           const trials::ServiceShiftResult& r) {
  nlohmann::json tasks = nlohmann::json::array(), burgers = nlohmann::json::array();
  for (const trials::ServiceTask& t : r.tasks) tasks.push_back(TaskJson(t));
  for (size_t i = 0; i < r.burgers.size(); ++i) burgers.push_back(BurgerJson(static_cast<int>(i), r.burgers[i]));
  return {{"shift", shift},
          {"seed", o.seed},
          {"ok", r.ok},
          {"message", r.message},
          {"shift_s", NumberOrNull(r.shift_s)},
          {"busy_s", NumberOrNull(r.busy_s)},
          {"idle_s", NumberOrNull(r.idle_s)},
          {"planning_s", NumberOrNull(r.planning_s)},
          {"longest_plan_wait_s", NumberOrNull(r.longest_plan_wait_s)},
          {"longest_planning_s", NumberOrNull(r.longest_planning_s)},
          {"planning_charge_s", NumberOrNull(o.planning_charge_s)},
          {"plans_over_charge", r.plans_over_charge},
          {"wall_s", NumberOrNull(r.wall_s)},
          {"collisions", r.collisions},
          {"scheduler", o.scheduler == trials::ServiceOptions::Scheduler::kExact ? "exact" : "earliest_deadline"},
          {"schedule_error_s", NumberOrNull(r.schedule_error_s)},
          {"rush_bound_s", NumberOrNull(r.rush_bound_s)},
          {"rush_packing_bound_s", NumberOrNull(r.rush_packing_bound_s)},
          {"conflicts", r.conflicts},
          {"tasks", tasks},
          {"burgers", burgers},
          {"draws", DrawsJson(o)},
          {"realism", trials::RealismToJson(s.realism, trials::DrawRealism(s.realism, o.seed))}};
}

nlohmann::json FailedShiftRecord(int shift, uint64_t seed, const std::string& why) {
  return {{"shift", shift},          {"seed", seed},        {"ok", false},  {"message", why},
          {"shift_s", 0.0},          {"busy_s", 0.0},       {"idle_s", 0.0}, {"planning_s", 0.0},
          {"longest_plan_wait_s", 0.0}, {"wall_s", nullptr}, {"collisions", 0},
          {"conflicts", nlohmann::json::array()}, {"tasks", nlohmann::json::array()},
          {"burgers", nlohmann::json::array()}};
}

nlohmann::json RunOneShift(const Scenario& s, int shift, const trials::ServiceOptions& drawn,
                           const std::string& frames_dir) {
  const Stopwatch watch;
  trials::ServiceOptions options = drawn;
  trials::ServiceShiftResult result;
  std::string error;
  // The true grill stands at the patties' told height moved by the drawn
  // offset (as PlaceBurgerAtLocation places a flip trial's).
  sim::ModelPtr model = sim::LoadModelFromFile(s.model, &error);
  sim::KitchenLayout layout;
  if (!model || !sim::ResolveKitchenLayout(model.get(), s.model, &layout, &error)) {
    result.message = error;
    return ShiftRecord(s, shift, options, result);
  }
  model.reset();
  if (!options.burgers.empty()) {
    options.world.grill_height_offset_m += options.burgers.front().location_W.z() - layout.grill_height_m;
  }
  if (!frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(frames_dir, ec);
  }
  trials::FrameSaver frames(frames_dir);
  if (!frames_dir.empty()) {
    options.on_task_end = [&frames](const std::string& task, const mjModel* m, mjData* d) {
      frames.Save(FileSafe(task), m, d);
    };
  }
  if (!options.IsValid(&error)) {
    result.message = "bad shift options: " + error;
  } else {
    result = trials::RunServiceShift(s.model, options);
  }
  nlohmann::json rec = ShiftRecord(s, shift, options, result);
  rec["process_wall_s"] = watch.ElapsedS();
  if (!frames.error().empty()) rec["frames_error"] = frames.error();
  return rec;
}

}  // namespace spatula::scenarios
