#include "planner/segment_nlp.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/behaviors.h"
#include "planner/initial_guess.h"
#include "planner/ipopt_solver.h"
#include "planner/sequence_planner.h"
#include "test/planner/planner_fixture.h"
#include "test/planner/transcription_checks.h"

namespace spatula::planner {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

class SegmentNlpTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_NO_FATAL_FAILURE(kitchen_.Load()); }

  // Every behaviour's problem at a Table I location, each starting where the
  // previous one's end pose is (by IK, not by solving).
  std::vector<SegmentProblem> AllProblems() {
    const Eigen::Vector3d p_b(0.75, 0.0, 0.072);
    const PlannerWorld& w = kitchen_.world;
    std::vector<SegmentProblem> problems;
    SegmentStart s{w.q_home, JointVec<double>::Zero()};
    problems.push_back(MakeGoToProblem(w, options_, kitchen_.burger, p_b, s));
    s.q = problems.back().q_goal;
    problems.push_back(MakeScoopProblem(w, options_, kitchen_.burger, p_b, s));
    s.q = problems.back().q_goal;
    problems.push_back(MakePickupProblem(w, options_, kitchen_.burger, p_b, s));
    s.q = problems.back().q_goal;
    problems.push_back(MakeFlipProblem(w, options_, kitchen_.burger, p_b, s));
    s.q = problems.back().q_goal;
    problems.push_back(MakeTurnBackProblem(w, options_, s));
    SitePoseTarget goal;
    goal.p_WS = Eigen::Vector3d(0.5, 0.55, 0.15);
    problems.push_back(MakeTranslateProblem(w, options_, SegmentStart{w.q_home, JointVec<double>::Zero()}, goal));
    for (const SegmentProblem& p : problems) EXPECT_TRUE(p.ok) << p.spec.name << ": " << p.message;
    return problems;
  }

  // A point near the guess, off every constraint surface.
  static std::vector<double> PerturbedGuess(SegmentNlp* nlp, const NodeTrajectory& guess, uint32_t seed) {
    std::vector<double> x(nlp->num_vars());
    nlp->Pack(guess, x.data());
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    for (double& v : x) v += u(rng);
    return x;
  }

  // Ipopt's derivative checker at each behaviour's guess. Its forward
  // differences (step 1e-7) lose digits on a large cost: with the default
  // time_weight the cost is ~1e5 and round-off alone reaches 2e-4 of a
  // gradient entry, over the checker's 1e-4. The cost terms are linear in
  // their weights, so small weights check the same code; the default
  // weights are checked by CostGradientMatchesCentralDifferences.
  void ExpectDerivativeCheckerPasses(bool second_order) {
    SolverOptions solver;
    solver.derivative_test = true;
    solver.derivative_test_second_order = second_order;
    options_.velocity_weight = 5;
    options_.time_weight = 100;
    for (SegmentProblem& p : AllProblems()) {
      SegmentNlp nlp(kitchen_.world.robot, p.spec);
      const SolveResult r = SolveSegment(&nlp, p.guess, solver);
      EXPECT_TRUE(r.derivative_test_passed) << p.spec.name << ":\n" << r.derivative_test_report.substr(0, 4000);
    }
  }

  test::KitchenPlanner kitchen_;
  PlannerOptions options_;
};

TEST_F(SegmentNlpTest, SizesAreThePapers) {
  const SegmentProblem p = MakeTurnBackProblem(kitchen_.world, options_,
                                               SegmentStart{kitchen_.world.q_home, JointVec<double>::Zero()});
  SegmentNlp nlp(kitchen_.world.robot, p.spec);
  // Section IV-C: Z in R^504, alpha in R^42, T: 547 decision variables.
  EXPECT_EQ(nlp.num_vars(), 547);
}

// The derivative tests below check every behaviour's rows; the flip's must
// include its landing aim (the flight model's sqrt and Rodrigues rotation),
// the release and fall-away rows and the cone at the burger's point.
TEST_F(SegmentNlpTest, FlipCarriesTheLandingAimTheDerivativeTestsCheck) {
  const std::vector<SegmentProblem> problems = AllProblems();
  ASSERT_EQ(problems[3].spec.name, kFlip);
  std::vector<std::string> names;
  for (const auto& c : problems[3].spec.constraints) names.push_back(c->name());
  EXPECT_THAT(names, ::testing::Contains(HasSubstr("landing aim")));
  EXPECT_THAT(names, ::testing::Contains(HasSubstr("release")));
  EXPECT_THAT(names, ::testing::Contains(HasSubstr("falls away")));
  EXPECT_THAT(names, ::testing::Contains(HasSubstr("friction cone where the burger rides")));
}

TEST_F(SegmentNlpTest, JacobianMatchesCentralDifferencesForEveryBehaviour) {
  for (SegmentProblem& p : AllProblems()) {
    SegmentNlp nlp(kitchen_.world.robot, p.spec);
    test::ExpectJacobianMatchesCentralDifferences(&nlp, PerturbedGuess(&nlp, p.guess, 11), p.spec.name);
  }
}

TEST_F(SegmentNlpTest, CostGradientMatchesCentralDifferences) {
  ASSERT_GT(options_.velocity_weight, 0);  // the defaults: every cost term on
  ASSERT_GT(options_.time_weight, 0);
  for (SegmentProblem& p : AllProblems()) {
    SegmentNlp nlp(kitchen_.world.robot, p.spec);
    std::vector<double> x = PerturbedGuess(&nlp, p.guess, 21);
    std::vector<double> grad(nlp.num_vars());
    nlp.CostGradient(x.data(), grad.data());
    // Step 1e-4: the cost is a quadratic plus a linear term, so central
    // differences have no truncation error and round-off is eps f / h.
    constexpr double kStep = 1e-4;
    for (int v = 0; v < nlp.num_vars(); ++v) {
      const double x0 = x[v];
      x[v] = x0 + kStep;
      const double fp = nlp.Cost(x.data());
      x[v] = x0 - kStep;
      const double fm = nlp.Cost(x.data());
      x[v] = x0;
      const double fd = (fp - fm) / (2 * kStep);
      ASSERT_NEAR(grad[v], fd, 1e-5 * (1 + std::abs(fd)) + 1e-16 * std::abs(fp) / kStep * 8)
          << p.spec.name << ": variable " << v;
    }
  }
}

TEST_F(SegmentNlpTest, HessianMatchesDifferencesOfTheLagrangianGradient) {
  std::mt19937 rng(12);
  for (SegmentProblem& p : AllProblems()) {
    SegmentNlp nlp(kitchen_.world.robot, p.spec);
    const std::vector<double> x = PerturbedGuess(&nlp, p.guess, 13);
    std::vector<double> lambda(nlp.num_constraints());
    std::normal_distribution<double> normal;
    for (double& l : lambda) l = normal(rng);
    // Every column of node 10, a u column, some alpha columns and T.
    std::vector<int> columns;
    for (int v = 0; v < 24; ++v) columns.push_back(nlp.q_index(10, 0) + v);
    for (int k : {0, 3, 6}) columns.push_back(nlp.alpha_index(k, 2));
    columns.push_back(nlp.T_index());
    test::ExpectHessianColumnsMatchDifferences(&nlp, x, /*sigma=*/0.7, lambda, columns, /*round_off=*/0.0,
                                               p.spec.name);
  }
}

TEST_F(SegmentNlpTest, CollocationDefectsVanishOnACubicTrajectory) {
  // Hermite-Simpson is exact for a cubic q(t): x = (q, qd) is then matched by
  // its cubic Hermite interpolant and Simpson's rule integrates it exactly.
  const SegmentProblem p = MakeTurnBackProblem(kitchen_.world, options_,
                                               SegmentStart{kitchen_.world.q_home, JointVec<double>::Zero()});
  SegmentNlp nlp(kitchen_.world.robot, p.spec);
  NodeTrajectory traj = p.guess;
  const double T = 0.9;
  traj.T = T;
  for (int i = 0; i < traj.num_nodes(); ++i) {
    const double t = T * i / (traj.num_nodes() - 1);
    for (int j = 0; j < kNumJoints; ++j) {
      const double a = 0.1 * (j + 1), b = -0.3 + 0.05 * j, c = 0.2, d = -0.4 + 0.1 * j;
      traj.q(i, j) = a + b * t + c * t * t + d * t * t * t;
      traj.qd(i, j) = b + 2 * c * t + 3 * d * t * t;
      traj.qdd(i, j) = 2 * c + 6 * d * t;
    }
  }
  std::vector<double> x(nlp.num_vars()), g(nlp.num_constraints());
  nlp.Pack(traj, x.data());
  nlp.Constraints(x.data(), g.data());
  int checked = 0;
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    if (nlp.row_info()[r].group.rfind("collocation", 0) == 0) {
      EXPECT_NEAR(g[r], 0.0, 1e-12) << "row " << r;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 10 * 24);  // 10 intervals, 12 midpoint defects + 12 Simpson rows
}

TEST_F(SegmentNlpTest, OutputRowsVanishOnTheBezierItself) {
  // q = P(t) exactly (y = 0) satisfies Constraint 7 and its initial conditions.
  const SegmentProblem p = MakeTurnBackProblem(kitchen_.world, options_,
                                               SegmentStart{kitchen_.world.q_home, JointVec<double>::Zero()});
  SegmentNlp nlp(kitchen_.world.robot, p.spec);
  BezierCoeffs alpha;
  for (int k = 0; k < kBezierCoeffs; ++k) {
    for (int j = 0; j < kNumJoints; ++j) alpha(k, j) = 0.1 * std::sin(1.3 * k + j);
  }
  alpha.row(1) = alpha.row(0);  // start at rest (qd_0 = 0)
  const NodeTrajectory traj = TrajectoryFromControlPoints(kitchen_.world.robot, 21, alpha, 0.7);
  std::vector<double> x(nlp.num_vars()), g(nlp.num_constraints());
  nlp.Pack(traj, x.data());
  nlp.Constraints(x.data(), g.data());
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    const std::string& group = nlp.row_info()[r].group;
    if (group.find("output") != std::string::npos || group.find("dynamics (eq. 7)") != std::string::npos) {
      EXPECT_NEAR(g[r], 0.0, 1e-9) << group << " row " << r;
    }
  }
}

// Ipopt's checker differences every variable and, for the Hessian, costs
// about one evaluation per constraint row: the first-order test runs on the
// full 21-node problems, the second-order one on 3-node problems, which have
// every row type of the 21-node ones.
TEST_F(SegmentNlpTest, IpoptFirstOrderDerivativeCheckerPassesOnEveryBehaviour) {
  ExpectDerivativeCheckerPasses(/*second_order=*/false);
}

TEST_F(SegmentNlpTest, IpoptSecondOrderDerivativeCheckerPassesOnEveryBehaviour) {
  options_.num_nodes = 3;
  ExpectDerivativeCheckerPasses(/*second_order=*/true);
}

// The scoop's running start: the scoop-ready tip stops scoop_approach_m short
// of the burger's edge (0 is the paper's Constraint 10).
TEST_F(SegmentNlpTest, ScoopReadyTipStopsTheApproachShortOfTheBurgersEdge) {
  const Eigen::Vector3d p_b(0.75, 0.0, 0.072);
  const double half_l = 0.5 * kitchen_.world.blade_length_m;
  for (const double approach_m : {0.0, 0.02, 0.035}) {
    options_.scoop_approach_m = approach_m;
    const BurgerTargets t = ComputeBurgerTargets(kitchen_.world, options_, kitchen_.burger, p_b);
    const double tip_x = t.scoop_ready.p_WS.x() + half_l * std::cos(options_.scoop_pitch_rad);
    EXPECT_NEAR(tip_x, p_b.x() - 0.5 * kitchen_.burger.diameter_m - approach_m, 1e-12) << approach_m;
  }
}

// With a contact pitch, the solved scoop flattens while the tip crosses the
// gap: where the tip reaches the burger's edge the pitch is the contact
// pitch, and it keeps o*_y at the start and ends flat (within the 0.03 rad
// band of the schedule and the 1 cm progress band).
TEST_F(SegmentNlpTest, SolvedScoopFlattensToTheContactPitchAcrossTheGap) {
  const Eigen::Vector3d p_b(0.75, 0.0, 0.072);
  options_.scoop_approach_m = 0.03;
  options_.scoop_contact_pitch_rad = 0.1;
  const PlannerWorld& w = kitchen_.world;
  SegmentProblem go_to = MakeGoToProblem(w, options_, kitchen_.burger, p_b, SegmentStart{w.q_home, {}});
  ASSERT_TRUE(go_to.ok) << go_to.message;
  SegmentProblem scoop =
      MakeScoopProblem(w, options_, kitchen_.burger, p_b, SegmentStart{go_to.q_goal, JointVec<double>::Zero()});
  ASSERT_TRUE(scoop.ok) << scoop.message;
  const PlannedSegment solved = SolveProblem(w, options_, std::move(scoop));
  ASSERT_TRUE(solved.result.success) << solved.message;
  const NodeTrajectory& traj = solved.result.trajectory;
  const double half_l = 0.5 * w.blade_length_m;
  const double edge_x = p_b.x() - 0.5 * kitchen_.burger.diameter_m;
  double pitch_at_edge = NAN, first_pitch = NAN, last_pitch = NAN;
  double prev_tip_x = -1e9, prev_pitch = NAN;
  for (int i = 0; i < traj.num_nodes(); ++i) {
    Vec3<double> p_WS;
    Mat3<double> R_WS;
    w.robot.SitePose<double>(traj.q.row(i).transpose(), &p_WS, &R_WS);
    const double pitch = EulerZYXFromRotation<double>(R_WS)[1];
    const double tip_x = p_WS.x() + half_l * std::cos(pitch);
    if (i == 0) first_pitch = pitch;
    last_pitch = pitch;
    // Between the two nodes around the edge, interpolate linearly.
    if (std::isnan(pitch_at_edge) && prev_tip_x < edge_x && tip_x >= edge_x) {
      const double s = (edge_x - prev_tip_x) / (tip_x - prev_tip_x);
      pitch_at_edge = prev_pitch + s * (pitch - prev_pitch);
    }
    prev_tip_x = tip_x;
    prev_pitch = pitch;
  }
  EXPECT_NEAR(first_pitch, options_.scoop_pitch_rad, 1e-5);  // go_to's goal, by inverse kinematics
  EXPECT_NEAR(last_pitch, 0.0, 1e-3);
  ASSERT_FALSE(std::isnan(pitch_at_edge)) << "the tip never reached the burger's edge";
  EXPECT_NEAR(pitch_at_edge, options_.scoop_contact_pitch_rad, 0.05);
}

TEST(PlannerOptionsTest, ScoopOptionsOutOfRangeNameTheValue) {
  PlannerOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  options.scoop_approach_m = 0.08;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("scoop_approach_m = 0.08 m is out of range [0, 0.05] m"));
  options = PlannerOptions{};
  options.scoop_contact_pitch_rad = 0.5;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("scoop_contact_pitch_rad = 0.5 must be NaN (o*_y) or in [0, scoop_pitch_rad = 0.314]"));
  options.scoop_contact_pitch_rad = 0.1;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  options = PlannerOptions{};
  options.scoop_max_duration_s = 0.1;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("scoop_max_duration_s = 0.1 s is out of range [0.25, 2] s"));
}

// Highest blade centre z over a plan's flip nodes, m.
double FlipPeakZ(const PlannerWorld& world, const Plan& plan) {
  double peak = -INFINITY;
  for (const PlannedSegment& s : plan.segments) {
    if (s.name != kFlip) continue;
    const NodeTrajectory& tr = s.result.trajectory;
    for (int i = 0; i < tr.num_nodes(); ++i) {
      Vec3<double> p_WS;
      Mat3<double> R_WS;
      world.robot.SitePose<double>(tr.q.row(i).transpose(), &p_WS, &R_WS);
      peak = std::max(peak, p_WS.z());
    }
  }
  return peak;
}

TEST_F(SegmentNlpTest, FlipHeightCapHoldsAtEveryNode) {
  const Eigen::Vector3d p_b(0.75, 0.0, 0.072);
  const SegmentStart home{kitchen_.world.q_home, JointVec<double>::Zero()};
  constexpr double kCapM = 0.25;
  PlannerOptions free_options = options_;
  free_options.flip_max_height_m = std::numeric_limits<double>::infinity();
  const Plan free = PlanPickupAndFlip(kitchen_.world, free_options, kitchen_.burger, p_b, home);
  ASSERT_TRUE(free.success) << free.message;
  EXPECT_GT(FlipPeakZ(kitchen_.world, free), p_b.z() + kCapM + 0.05) << "the cap would change nothing";
  PlannerOptions capped = options_;
  capped.flip_max_height_m = kCapM;
  const Plan low = PlanPickupAndFlip(kitchen_.world, capped, kitchen_.burger, p_b, home);
  ASSERT_TRUE(low.success) << low.message;
  EXPECT_LE(FlipPeakZ(kitchen_.world, low), p_b.z() + kCapM + 1e-6);
  capped.flip_max_height_m = 0.1;
  std::string error;
  EXPECT_FALSE(capped.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("flip_max_height_m = 0.1 m is out of range [0.15, 1] m (or infinite: no cap)"));
}

TEST_F(SegmentNlpTest, ScoopPressLowersEveryScoopTargetByItsDepth) {
  const Eigen::Vector3d p_b(0.75, 0.0, 0.072);
  PlannerOptions told_options = options_;
  told_options.scoop_press_m = 0;  // the paper's scoop, at the told height
  const BurgerTargets told = ComputeBurgerTargets(kitchen_.world, told_options, kitchen_.burger, p_b);
  PlannerOptions pressed_options = options_;
  pressed_options.scoop_press_m = 0.0015;
  const BurgerTargets pressed = ComputeBurgerTargets(kitchen_.world, pressed_options, kitchen_.burger, p_b);
  EXPECT_DOUBLE_EQ(told.grill_height_m, p_b.z());
  EXPECT_NEAR(pressed.grill_height_m, p_b.z() - 0.0015, 1e-12);
  for (const auto& [a, b] : {std::pair{told.scoop_ready, pressed.scoop_ready}, {told.under_burger, pressed.under_burger},
                             {told.lifted, pressed.lifted}}) {
    EXPECT_NEAR(b.p_WS.z(), a.p_WS.z() - 0.0015, 1e-12);
    EXPECT_NEAR(b.p_WS.x(), a.p_WS.x(), 1e-12);
  }
  pressed_options.scoop_press_m = 0.01;
  std::string error;
  EXPECT_FALSE(pressed_options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("scoop_press_m = 0.01 m is out of range [0, 0.005] m"));
}

TEST(IpoptOptionsTest, NamesTheBadOptionAndItsRange) {
  std::string error;
  EXPECT_TRUE(ValidateIpoptOptions({{"mu_init", "0.01"}, {"max_iter", "5"}, {"mu_strategy", "monotone"}}, &error))
      << error;
  EXPECT_FALSE(ValidateIpoptOptions({{"no_such_option", "1"}}, &error));
  EXPECT_THAT(error, HasSubstr("Ipopt option no_such_option does not exist"));
  EXPECT_FALSE(ValidateIpoptOptions({{"mu_init", "-1"}}, &error));
  EXPECT_THAT(error, HasSubstr("mu_init = '-1' is not valid; allowed: a number > 0"));
  EXPECT_FALSE(ValidateIpoptOptions({{"max_iter", "2.5"}}, &error));
  EXPECT_THAT(error, HasSubstr("max_iter = '2.5' is not valid; allowed: an integer >= 0"));
  EXPECT_FALSE(ValidateIpoptOptions({{"mu_strategy", "bogus"}}, &error));
  EXPECT_THAT(error, HasSubstr("allowed: one of monotone, adaptive"));
}

TEST_F(SegmentNlpTest, ExtraIpoptOptionsReachTheSolver) {
  const SegmentProblem p = MakeTurnBackProblem(kitchen_.world, options_,
                                               SegmentStart{kitchen_.world.q_home, JointVec<double>::Zero()});
  SegmentNlp nlp(kitchen_.world.robot, p.spec);
  SolverOptions solver;
  solver.ipopt = {{"max_iter", "2"}};
  const SolveResult capped = SolveSegment(&nlp, p.guess, solver);
  EXPECT_EQ(capped.status_name, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(capped.iterations, 2);
  // A failed solve names Ipopt's status and the worst violated group.
  EXPECT_FALSE(capped.success);
  EXPECT_FALSE(capped.worst_group.empty());
  EXPECT_GT(capped.max_violation, 0);
  EXPECT_THAT(capped.message, AllOf(HasSubstr("turn_back: Maximum_Iterations_Exceeded after 2 iterations"),
                                    HasSubstr("worst violation: " + capped.worst_group),
                                    HasSubstr("violated by")));
  solver.ipopt = {{"max_iter", "-3"}};
  const SolveResult refused = SolveSegment(&nlp, p.guess, solver);
  EXPECT_FALSE(refused.success);
  EXPECT_THAT(refused.message, HasSubstr("max_iter = '-3' is not valid"));
}

TEST(BurgerLocationTest, RejectsNaNAndOffGrillLocationsWithTheBound) {
  PlannerWorld world;
  world.grill_height_m = 0.072;
  world.grill_x_range_m = Eigen::Vector2d(0.55, 0.95);
  world.grill_y_range_m = Eigen::Vector2d(-0.55, 0.25);
  world.site_lower_m = Eigen::Vector3d(0.15, -0.80, 0.0);
  world.site_upper_m = Eigen::Vector3d(1.05, 0.80, 1.0);
  std::string error;
  EXPECT_FALSE(ValidateBurgerLocation(world, Eigen::Vector3d(NAN, 0, 0.072), &error));
  EXPECT_THAT(error, HasSubstr("x = nan is not a finite number"));
  EXPECT_FALSE(ValidateBurgerLocation(world, Eigen::Vector3d(1.9, 0, 0.072), &error));
  EXPECT_THAT(error, HasSubstr("burger location x = 1.9 m is outside the grill [0.55, 0.95] m"));
  EXPECT_FALSE(ValidateBurgerLocation(world, Eigen::Vector3d(0.7, 0, 0.2), &error));
  EXPECT_THAT(error, HasSubstr("z = 0.2 m"));
  EXPECT_TRUE(ValidateBurgerLocation(world, Eigen::Vector3d(0.75, -0.45, 0.073), &error)) << error;
}

}  // namespace
}  // namespace spatula::planner
