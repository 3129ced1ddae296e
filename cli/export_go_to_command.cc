// spatula export-go-to: one go_to NLP (Constraint 10, from home to the
// scoop-ready pose of a burger) written out as JSON with everything another
// solver needs to build the same problem, and spatula's own cold solve of it.
// bench/casadi_go_to.py builds it again in CasADi and times both. With
// --solve-only it writes nothing and prints the solve as one JSON line, so
// that a bench can alternate fresh spatula processes with its own solves.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/options.h"
#include "common/atomic_file.h"
#include "planner/behaviors.h"
#include "planner/ipopt_solver.h"
#include "planner/segment_nlp.h"
#include "planner/sequence_planner.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "trials/planner_world.h"

namespace spatula::cli {
namespace {

struct ExportArgs {
  std::string model = sim::kDefaultModelPath;
  std::string out = "go_to_nlp.json";
  /// Burger bottom centre, m, world: Table I's first location by default.
  std::array<double, 3> burger = {0.64, -0.33, 0.073};
  bool solve_only = false;
  /// The transcription spatula's timed solve uses (the default: auto, which
  /// solves go_to condensed); the exported NLP is always the paper's.
  planner::Transcription transcription = planner::PlannerOptions{}.transcription;
};

int Fail(const std::string& message, int code = 2) {
  std::fprintf(stderr, "spatula export-go-to: %s\n", message.c_str());
  return code;
}

// JSON has no infinity: +-inf become the strings "inf" and "-inf" (Python's
// float() reads both), finite numbers stay numbers.
nlohmann::json Number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}
template <typename Vec>
nlohmann::json Numbers(const Vec& v) {
  nlohmann::json out = nlohmann::json::array();
  for (int k = 0; k < static_cast<int>(v.size()); ++k) out.push_back(Number(v[k]));
  return out;
}
// A 3x3 matrix as three rows.
nlohmann::json Rows(const Eigen::Matrix3d& R) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) out.push_back({R(r, 0), R(r, 1), R(r, 2)});
  return out;
}

// The rigid-body model the planner's RNEA uses (planner/robot_model.h), link
// by link in MuJoCo's conventions.
nlohmann::json RobotJson(const planner::RobotModel& robot) {
  nlohmann::json links = nlohmann::json::array();
  for (const planner::LinkParams& L : robot.links()) {
    links.push_back({{"body_name", L.body_name},
                     {"joint_name", L.joint_name},
                     {"p_PB_m", Numbers(L.p_PB)},
                     {"R_PB", Rows(L.R_PB)},
                     {"axis_B", Numbers(L.axis_B)},
                     {"p_BJ_m", Numbers(L.p_BJ)},
                     {"mass_kg", L.mass_kg},
                     {"p_BCm_m", Numbers(L.p_BCm)},
                     {"I_BCm_B_kgm2", Rows(L.I_BCm_B)},
                     {"armature_kgm2", L.armature_kgm2},
                     {"damping_nms", L.damping_nms}});
  }
  return {{"links", links},
          {"p_L6S_m", Numbers(robot.p_L6S())},
          {"R_L6S", Rows(robot.R_L6S())},
          {"gravity_W_m_s2", Numbers(robot.gravity_W())}};
}

// The spec, its node constraints by name, nodes and bounds, and the
// transcription's own bounds and values at `x` (the guess), so that a peer
// can check row by row that it built the same NLP.
nlohmann::json NlpJson(const planner::PlannerWorld& world, const planner::SegmentProblem& problem,
                       const planner::SitePoseTarget& goal, double grill_height_m, planner::SegmentNlp* nlp) {
  const planner::SegmentSpec& spec = problem.spec;
  nlohmann::json constraints = nlohmann::json::array();
  for (const auto& c : spec.constraints) {
    constraints.push_back(
        {{"name", c->name()}, {"nodes", c->nodes()}, {"lower", Numbers(c->lower())}, {"upper", Numbers(c->upper())}});
  }
  const int n = nlp->num_vars(), m = nlp->num_constraints();
  std::vector<double> x_lower(n), x_upper(n), g_lower(m), g_upper(m), x0(n), g0(m);
  nlp->VariableBounds(x_lower.data(), x_upper.data());
  nlp->ConstraintBounds(g_lower.data(), g_upper.data());
  nlp->Pack(problem.guess, x0.data());
  nlp->Constraints(x0.data(), g0.data());
  return {{"num_nodes", spec.num_nodes},
          {"num_vars", n},
          {"num_constraints", m},
          {"bezier_degree", planner::kBezierDegree},
          {"variable_order", "per node (q, qd, qdd, u), then alpha (7 x 6, row-major by coefficient), then T"},
          {"epsilon_1_s", spec.epsilon},
          {"torque_weight", spec.torque_weight},
          {"velocity_weight", spec.velocity_weight},
          {"time_weight", spec.time_weight},
          {"t_min_s", spec.t_min_s},
          {"t_max_s", spec.t_max_s},
          {"q_start_rad", Numbers(spec.q_start)},
          {"qd_start_rad_s", Numbers(spec.qd_start)},
          {"q_lower_rad", Numbers(spec.q_lower)},
          {"q_upper_rad", Numbers(spec.q_upper)},
          {"qd_limit_rad_s", Numbers(spec.qd_limit)},
          {"qdd_limit_rad_s2", Numbers(spec.qdd_limit)},
          {"u_limit_nm", Numbers(spec.u_limit)},
          {"end_at_rest", spec.end_at_rest},
          {"fix_end_q", spec.fix_end_q},
          {"q_end_rad", Numbers(spec.q_end)},
          {"goal", {{"p_WS_m", Numbers(goal.p_WS)}, {"R_WS", Rows(goal.R_WS)}}},
          {"grill_height_m", grill_height_m},
          {"blade_length_m", world.blade_length_m},
          {"blade_width_m", world.blade_width_m},
          {"node_constraints", constraints},
          {"x_lower", Numbers(x_lower)},
          {"x_upper", Numbers(x_upper)},
          {"g_lower", Numbers(g_lower)},
          {"g_upper", Numbers(g_upper)},
          {"guess", {{"x", Numbers(x0)}, {"cost", nlp->Cost(x0.data())}, {"g", Numbers(g0)}}}};
}

nlohmann::json SolveJson(const planner::SolveResult& r) {
  return {{"status", r.status_name},   {"success", r.success},
          {"iterations", r.iterations}, {"cost", r.cost},
          {"T_s", r.trajectory.T},      {"solve_time_s", r.solve_time_s},
          {"max_violation", r.max_violation}};
}

int RunExport(const ExportArgs& args) {
  std::string error;
  sim::ModelPtr model = sim::LoadModelFromFile(args.model, &error);
  if (!model) return Fail(error);
  sim::KitchenLayout layout;
  if (!sim::ResolveKitchenLayout(model.get(), args.model, &layout, &error)) return Fail(error);
  planner::PlannerWorld world;
  if (!trials::MakePlannerWorld(model.get(), layout, &world, &error)) return Fail(error);
  const planner::BurgerParams burger = trials::BurgerParamsFromModel(model.get());
  const Eigen::Vector3d p_b(args.burger[0], args.burger[1], args.burger[2]);
  if (!planner::ValidateBurgerLocation(world, p_b, &error)) return Fail("--burger: " + error);

  // The library's defaults throughout: the go_to every plan starts with.
  const planner::PlannerOptions options;
  const planner::SegmentStart home{world.q_home, planner::JointVec<double>::Zero()};
  const planner::SegmentProblem problem = planner::MakeGoToProblem(world, options, burger, p_b, home);
  if (!problem.ok) return Fail(problem.message, 1);
  const planner::BurgerTargets targets = planner::ComputeBurgerTargets(world, options, burger, p_b);
  nlohmann::json nlp_json;
  if (!args.solve_only) {
    planner::SegmentNlp described(world.robot, problem.spec);
    nlp_json = NlpJson(world, problem, targets.scoop_ready, targets.grill_height_m, &described);
  }

  // One cold solve from the guess in spatula's chosen transcription, one
  // attempt (no retries: the peer gets one too): SolveProblem's first, on an
  // NLP of its own so that no value cached above helps it.
  planner::PlannerOptions timed_options = options;
  timed_options.transcription = args.transcription;
  timed_options.max_attempts = 1;
  const planner::PlannedSegment timed = planner::SolveProblem(world, timed_options, problem);
  const planner::SolveResult& result = timed.result;
  nlohmann::json solve = SolveJson(result);
  solve["transcription"] = planner::TranscriptionName(timed.transcription);
  if (args.solve_only) {
    std::printf("%s\n", solve.dump().c_str());
    return result.success ? 0 : 1;
  }
  // The paper transcription's own solution of the exported NLP: what the
  // peer, solving that NLP, must reach.
  planner::SegmentNlp nlp(world.robot, problem.spec);
  const planner::SolveResult paper = planner::SolveSegment(&nlp, problem.guess, options.solver);
  nlohmann::json paper_solve = SolveJson(paper);
  std::vector<double> x(nlp.num_vars());
  nlp.Pack(paper.trajectory, x.data());
  paper_solve["x"] = Numbers(x);

  nlohmann::json ipopt = nlohmann::json::array();
  for (const auto& [name, value] : planner::BaseIpoptOptions(options.solver)) ipopt.push_back({name, value});
  nlohmann::json doc = {{"format", "spatula go_to NLP, version 1"},
                        {"burger_p_W_m", Numbers(p_b)},
                        {"robot", RobotJson(world.robot)},
                        {"nlp", nlp_json},
                        {"ipopt_options", ipopt},
                        {"ipopt_max_wall_time_s", options.solver.max_wall_time_s},
                        {"spatula_solve", solve},
                        {"spatula_paper_solve", paper_solve}};
  if (!WriteFileAtomically(args.out, doc.dump(1) + "\n", &error)) return Fail(error, 1);
  std::printf("go_to at (%.3f, %.3f, %.3f): %s\nwrote %s\n", p_b.x(), p_b.y(), p_b.z(), result.message.c_str(),
              args.out.c_str());
  return result.success ? 0 : 1;
}

}  // namespace

void AddExportGoToCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app->add_subcommand(
      "export-go-to", "One go_to NLP as JSON (robot, bounds, constraints, guess) with spatula's cold solve of it, "
                      "for a peer solver (bench/casadi_go_to.py)");
  cmd->add_option("--out", args->out, "JSON to write")->capture_default_str();
  cmd->add_option("--model", args->model, "MJCF world")->capture_default_str();
  AddPointOption(cmd, "--burger", &args->burger, "burger bottom centre X,Y,Z, m (default: Table I's first)");
  AddTranscriptionOption(cmd, &args->transcription,
                         "the transcription of spatula's timed solve (the exported NLP is the paper's)");
  cmd->add_flag("--solve-only", args->solve_only,
                "write nothing: solve once, cold, and print the solve (time, iterations, cost, T) as one JSON line");
  cmd->callback([args, exit_code] { *exit_code = RunExport(*args); });
}

}  // namespace spatula::cli
