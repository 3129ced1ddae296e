// spatula plan: plans translate or pickup-and-flip and writes plan.json.
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.h"
#include "cli/options.h"
#include "planner/plan_io.h"
#include "planner/plan_library.h"
#include "planner/sequence_planner.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "trials/believed_world.h"
#include "trials/planner_factory.h"
#include "trials/planner_world.h"

namespace spatula::cli {
namespace {

struct PlanArgs {
  std::string model = sim::kDefaultModelPath;
  std::string behavior = "flip";
  std::array<double, 3> burger{};
  bool has_burger = false;
  std::vector<std::string> from = {"home"};  ///< "home" or X, Y, Z (CLI11 checked each is a finite number)
  std::vector<double> to;
  std::string out = "plan.json";
  std::string cone = "physical";
  planner::PlannerOptions planner;  ///< the library's defaults, changed by the options
  std::string planner_kind = "collocation";  ///< --planner
  int print_level = 0;
  std::vector<std::string> ipopt;
  PlanLibraryArgs library;
};

int Fail(const std::string& message, int code = 2) {
  std::fprintf(stderr, "spatula plan: %s\n", message.c_str());
  return code;
}

void PrintSegment(const planner::PlannedSegment& s) {
  std::printf("  %-10s %-9s %-28s iters %4d  %7.3f s  T %.3f s  cost %10.2f  violation %.1e%s%s\n",
              s.name.c_str(), planner::TranscriptionName(s.transcription), s.result.status_name.c_str(),
              s.result.iterations, s.result.solve_time_s,
              s.result.trajectory.T, s.result.cost, s.result.max_violation,
              s.attempts > 1 ? ("  (" + std::to_string(s.attempts) + " attempts)").c_str() : "",
              s.result.warm_started ? "  (warm)" : "");
  if (!s.result.success) std::printf("    %s\n", s.message.c_str());
}

// A planned motion of a registered planner as the plan file's segments.
planner::Plan AsPlan(const trials::PlannedMotion& motion) {
  planner::Plan plan;
  plan.success = motion.success;
  plan.message = motion.message;
  for (const trials::PlannedMotionSegment& m : motion.segments) {
    planner::PlannedSegment s;
    s.name = m.name;
    s.attempts = 1;
    s.message = m.message;
    s.result.success = m.success;
    s.result.status_name = m.status;
    s.result.iterations = m.iterations;
    s.result.solve_time_s = m.solve_time_s;
    s.result.message = m.message;
    s.result.trajectory = m.trajectory;
    plan.total_solve_time_s += m.solve_time_s;
    plan.segments.push_back(std::move(s));
  }
  return plan;
}

// The plan of a planner other than the collocation one (--planner), made
// through the registry in the kitchen as the robot believes it (the nominal
// model, nothing else told).
bool PlanWithRegistry(const PlanArgs& args, const mjModel* model, const planner::PlannerOptions& options,
                      const planner::SegmentStart& start, planner::Plan* plan, std::string* error) {
  const std::optional<trials::BelievedWorld> believed = trials::MakeBelievedWorld(
      model, args.model, trials::Belief{}, std::nan(""), sim::TrackerOptions{}, error);
  if (!believed) return false;
  const std::unique_ptr<trials::TrialPlanner> made =
      trials::MakeTrialPlanner({args.planner_kind, options, nullptr}, *believed, error);
  if (!made) return false;
  if (args.behavior == "flip") {
    trials::FlipRequest request;
    request.p_b_W = Eigen::Vector3d(args.burger[0], args.burger[1], args.burger[2]);
    request.q_start = start.q;
    *plan = AsPlan(made->PlanPickupAndFlip(request));
    return true;
  }
  if (args.to.size() != 3) {
    *error = "--planner " + args.planner_kind + " translates to a flat blade: --to X,Y,Z";
    return false;
  }
  trials::TranslateRequest request;
  request.q_start = start.q;
  request.qd_start = start.qd;
  request.p_WS_goal = Eigen::Vector3d(args.to[0], args.to[1], args.to[2]);
  trials::PlannedMotion motion;
  motion.segments.push_back(made->PlanTranslate(request));
  motion.success = motion.segments.back().success;
  motion.message = motion.segments.back().message;
  *plan = AsPlan(motion);
  return true;
}

void PrintMotionSegment(const planner::PlannedSegment& s) {
  std::printf("  %-10s %-18s evaluations %5d  %7.3f s  T %.3f s\n", s.name.c_str(), s.result.status_name.c_str(),
              s.result.iterations, s.result.solve_time_s, s.result.trajectory.T);
  if (!s.result.success) std::printf("    %s\n", s.message.c_str());
}

int RunPlan(const PlanArgs& args) {
  std::string error;
  if (!CheckPlannerKind(args.planner_kind, &error)) return Fail(error);
  sim::ModelPtr model = sim::LoadModelFromFile(args.model, &error);
  if (!model) return Fail(error);
  sim::KitchenLayout layout;
  if (!sim::ResolveKitchenLayout(model.get(), args.model, &layout, &error)) return Fail(error);
  planner::PlannerWorld world;
  if (!trials::MakePlannerWorld(model.get(), layout, &world, &error)) return Fail(error);

  planner::PlannerOptions options = args.planner;
  options.solver.print_level = args.print_level;
  if (!ParseIpoptOptions(args.ipopt, &options.solver.ipopt, &error)) return Fail(error);
  if (!planner::ParseConeModel(args.cone, &options.cone)) {
    return Fail("--cone " + args.cone + " is not one of physical, pyramid, paper");
  }
  if (!options.IsValid(&error)) return Fail(error);

  // Where the arm starts: home, or the blade flat at a point (by IK).
  planner::SegmentStart start;
  start.q = world.q_home;
  if (args.from != std::vector<std::string>{"home"}) {
    double p[3];
    if (args.from.size() != 3 || !CLI::detail::lexical_cast(args.from[0], p[0]) ||
        !CLI::detail::lexical_cast(args.from[1], p[1]) || !CLI::detail::lexical_cast(args.from[2], p[2])) {
      return Fail("--from " + CLI::detail::join(args.from, ",") + " must be 'home' or X,Y,Z in m");
    }
    planner::SitePoseTarget t;
    t.p_WS = Eigen::Vector3d(p[0], p[1], p[2]);
    const planner::IkResult ik = planner::SolveInverseKinematics(world.robot, t, world.q_home);
    if (!ik.success) {
      return Fail("--from " + CLI::detail::join(args.from, ",") + ": the blade cannot lie flat there, " + ik.message);
    }
    start.q = ik.q;
  }

  planner::PlanFileHeader header;
  header.model = args.model;
  for (const char* j : sim::kJointNames) header.joint_names.push_back(j);
  header.site = sim::kSpatulaSiteName;
  header.mu = options.mu;
  header.cone = planner::ConeModelName(options.cone);
  header.behavior = args.behavior;
  header.planner = args.planner_kind;

  planner::Plan plan;
  if (args.planner_kind != "collocation") {
    if (args.behavior != "flip" && args.behavior != "translate") {
      return Fail("--behavior " + args.behavior + " is not one of flip, translate");
    }
    if (args.behavior == "flip") {
      if (!args.has_burger) return Fail("--burger X,Y,Z (m, the burger's bottom centre) is required for a flip");
      const Eigen::Vector3d p_b(args.burger[0], args.burger[1], args.burger[2]);
      if (!planner::ValidateBurgerLocation(world, p_b, &error)) return Fail("--burger: " + error);
      header.burger.assign(args.burger.begin(), args.burger.end());
    }
    if (!PlanWithRegistry(args, model.get(), options, start, &plan, &error)) return Fail(error);
  } else if (args.behavior == "flip") {
    if (!args.has_burger) return Fail("--burger X,Y,Z (m, the burger's bottom centre) is required for a flip");
    const Eigen::Vector3d p_b(args.burger[0], args.burger[1], args.burger[2]);
    // The grill's ranges are the world's: checked now that it is loaded.
    if (!planner::ValidateBurgerLocation(world, p_b, &error)) return Fail("--burger: " + error);
    header.burger.assign(args.burger.begin(), args.burger.end());
    const planner::BurgerParams burger = trials::BurgerParamsFromModel(model.get());
    std::string note;
    const std::shared_ptr<const planner::PlanLibrary> library =
        LoadPlanLibrary(args.library, world, burger, options, &note);
    std::printf("%s\n", note.c_str());
    plan = planner::PlanPickupAndFlipFromLibrary(world, options, burger, p_b, start, library.get());
  } else if (args.behavior == "translate") {
    const std::vector<double>& p = args.to;
    if (p.size() != 3 && p.size() != 6) {
      return Fail("--to must be X,Y,Z or X,Y,Z,ox,oy,oz (m, rad); got " + std::to_string(p.size()) + " numbers");
    }
    planner::SitePoseTarget goal;
    goal.p_WS = Eigen::Vector3d(p[0], p[1], p[2]);
    if (p.size() == 6) goal.R_WS = planner::RotationFromEulerZYX<double>(Eigen::Vector3d(p[3], p[4], p[5]));
    plan = planner::PlanTranslate(world, options, start, goal);
  } else {
    return Fail("--behavior " + args.behavior + " is not one of flip, translate");
  }

  std::printf("%s plan (%s planner, %s cone, mu %.2f):\n", args.behavior.c_str(), args.planner_kind.c_str(),
              header.cone.c_str(), options.mu);
  for (const planner::PlannedSegment& s : plan.segments) {
    if (args.planner_kind == "collocation") {
      PrintSegment(s);
    } else {
      PrintMotionSegment(s);
    }
  }
  std::printf("%s; total solve time %.3f s\n", plan.success ? "planned" : "FAILED", plan.total_solve_time_s);
  if (!plan.success) std::printf("  %s\n", plan.message.c_str());
  if (!planner::WritePlanJson(args.out, header, plan, &error)) return Fail(error, 1);
  std::printf("wrote %s\n", args.out.c_str());
  return plan.success ? 0 : 1;
}

}  // namespace

bool ParseIpoptOptions(const std::vector<std::string>& texts,
                       std::vector<std::pair<std::string, std::string>>* options, std::string* error) {
  options->clear();
  for (const std::string& text : texts) {
    const size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
      *error = "--ipopt '" + text + "' must be NAME=VALUE (an Ipopt option)";
      return false;
    }
    options->emplace_back(text.substr(0, eq), text.substr(eq + 1));
  }
  if (!planner::ValidateIpoptOptions(*options, error)) {
    *error = "--ipopt: " + *error;
    return false;
  }
  return true;
}

void AddPlanCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app->add_subcommand(
      "plan", "Plan a behaviour (by direct collocation, or with --planner's) and write plan.json");
  cmd->add_option("--behavior", args->behavior, "flip (pickup and flip) or translate")->capture_default_str();
  CLI::Option* burger = AddPointOption(cmd, "--burger", &args->burger, "flip: burger bottom centre X,Y,Z, m");
  cmd->add_option("--from", args->from, "start: 'home' or the flat blade at X,Y,Z, m")
      ->delimiter(',')
      ->expected(1, 3)
      ->check(CLI::IsMember(std::vector<std::string>{"home"}) | FiniteNumber())
      ->default_str("home");
  AddNumberListOption(cmd, "--to", &args->to, 3, 6, "translate: goal X,Y,Z[,ox,oy,oz], m and rad");
  cmd->add_option("--out", args->out, "plan file to write")->capture_default_str();
  cmd->add_option("--model", args->model, "MJCF world")->capture_default_str();
  cmd->add_option("--mu", args->planner.mu, "friction coefficient for the cone")
      ->check(InRange(kBladeFriction))
      ->capture_default_str();
  cmd->add_option("--cone", args->cone, "physical, pyramid (eq. 5) or paper (eq. 20)")->capture_default_str();
  AddPlannerKindOption(cmd, &args->planner_kind);
  AddCostOptions(cmd, &args->planner);
  cmd->add_option("--epsilon", args->planner.epsilon, "output convergence rate of Constraint 7, 1/s")
      ->check(InRange(kOutputRate))
      ->capture_default_str();
  cmd->add_option("--nodes", args->planner.num_nodes, "collocation nodes N+1 (odd)")
      ->check(InRange(kNumNodes))
      ->capture_default_str();
  AddFlipMaxHeightOption(cmd, &args->planner);
  cmd->add_option("--print-level", args->print_level, "Ipopt print level 0..12")->capture_default_str();
  cmd->add_option("--ipopt", args->ipopt, "NAME=VALUE: an Ipopt option set after ours (repeatable)");
  AddPlanLibraryOptions(cmd, &args->library);
  cmd->callback([args, burger, exit_code] {
    args->has_burger = burger->count() > 0;
    *exit_code = RunPlan(*args);
  });
}

}  // namespace spatula::cli
