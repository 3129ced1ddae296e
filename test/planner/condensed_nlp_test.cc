#include "planner/condensed_nlp.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "planner/behaviors.h"
#include "planner/ipopt_solver.h"
#include "planner/segment_nlp.h"
#include "planner/sequence_planner.h"
#include "test/planner/planner_fixture.h"
#include "test/planner/transcription_checks.h"

namespace spatula::planner {
namespace {

class CondensedNlpTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_NO_FATAL_FAILURE(kitchen_.Load()); }

  std::vector<SegmentProblem> AllProblems(bool moving_starts = true) {
    return kitchen_.AllSegmentProblems(options_, Eigen::Vector3d(0.75, 0.0, 0.072), moving_starts);
  }

  static std::vector<double> PerturbedGuess(CondensedNlp* nlp, const NodeTrajectory& guess, uint32_t seed) {
    std::vector<double> x(nlp->num_vars());
    nlp->Pack(guess, x.data());
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    for (double& v : x) v += u(rng);
    return x;
  }

  test::KitchenPlanner kitchen_;
  PlannerOptions options_;
};

TEST_F(CondensedNlpTest, ThirtyOneVariablesAlphaTwoToSixAndT) {
  for (SegmentProblem& p : AllProblems()) {
    CondensedNlp nlp(kitchen_.world.robot, p.spec);
    EXPECT_EQ(nlp.num_vars(), 31) << p.spec.name;
  }
}

// Every condensed NLP is solved unscaled and without Ipopt's damping of
// one-sided bounds (CondensedNlp::IpoptOptions).
TEST_F(CondensedNlpTest, SolvesUnscaledAndUndamped) {
  int segments = 0;
  for (SegmentProblem& p : AllProblems()) {
    CondensedNlp nlp(kitchen_.world.robot, p.spec);
    const std::vector<std::pair<std::string, std::string>> options = nlp.IpoptOptions();
    const auto has = [&](const char* name, const char* value) {
      return std::find(options.begin(), options.end(), std::make_pair(std::string(name), std::string(value))) !=
             options.end();
    };
    EXPECT_TRUE(has("nlp_scaling_method", "none")) << p.spec.name;
    EXPECT_TRUE(has("kappa_d", "0")) << p.spec.name;
    ++segments;
  }
  EXPECT_EQ(segments, 5);
}

TEST_F(CondensedNlpTest, JacobianMatchesCentralDifferencesForEveryBehaviour) {
  for (SegmentProblem& p : AllProblems()) {
    CondensedNlp nlp(kitchen_.world.robot, p.spec);
    test::ExpectJacobianMatchesCentralDifferences(&nlp, PerturbedGuess(&nlp, p.guess, 11), p.spec.name);
  }
}

TEST_F(CondensedNlpTest, CostGradientMatchesCentralDifferences) {
  ASSERT_GT(options_.velocity_weight, 0);
  ASSERT_GT(options_.time_weight, 0);
  for (SegmentProblem& p : AllProblems()) {
    CondensedNlp nlp(kitchen_.world.robot, p.spec);
    std::vector<double> x = PerturbedGuess(&nlp, p.guess, 21);
    std::vector<double> grad(nlp.num_vars());
    nlp.CostGradient(x.data(), grad.data());
    constexpr double kStep = 1e-6;
    for (int v = 0; v < nlp.num_vars(); ++v) {
      const double x0 = x[v];
      x[v] = x0 + kStep;
      const double fp = nlp.Cost(x.data());
      x[v] = x0 - kStep;
      const double fm = nlp.Cost(x.data());
      x[v] = x0;
      const double fd = (fp - fm) / (2 * kStep);
      // Round-off of the differences: eps |f| / h.
      ASSERT_NEAR(grad[v], fd, test::kFdRelTol * (1 + std::abs(fd)) + 4e-16 * std::abs(fp) / kStep)
          << p.spec.name << ": variable " << v;
    }
  }
}

// Every column: the condensed Hessian is dense and the T column carries the
// node states' own curvature in T.
TEST_F(CondensedNlpTest, HessianMatchesDifferencesOfTheLagrangianGradient) {
  std::mt19937 rng(12);
  for (SegmentProblem& p : AllProblems()) {
    CondensedNlp nlp(kitchen_.world.robot, p.spec);
    const std::vector<double> x = PerturbedGuess(&nlp, p.guess, 13);
    std::vector<double> lambda(nlp.num_constraints());
    std::normal_distribution<double> normal;
    for (double& l : lambda) l = normal(rng);
    const double sigma = 0.7;
    // The differences' round-off: eps |grad L| / h, with |grad L| ~ 1e5
    // from the torque cost (the step's truncation is ~h^2 |L'''| ~ 1e-8).
    const double round_off =
        1e-15 * test::LagrangianGradient(&nlp, x, sigma, lambda).cwiseAbs().maxCoeff() / test::kFdStep;
    std::vector<int> columns(nlp.num_vars());
    for (int v = 0; v < nlp.num_vars(); ++v) columns[v] = v;
    test::ExpectHessianColumnsMatchDifferences(&nlp, x, sigma, lambda, columns, round_off, p.spec.name);
  }
}

// The two transcriptions of the same task reach the same plan: the paper's
// node states follow P(t) to Hermite-Simpson accuracy, the condensed ones
// exactly.
TEST_F(CondensedNlpTest, PlansTheSameMotionAsThePapersTranscription) {
  const SegmentStart home{kitchen_.world.q_home, JointVec<double>::Zero()};
  for (const Eigen::Vector3d& p_b : {Eigen::Vector3d(0.75, 0.0, 0.072), Eigen::Vector3d(0.66, -0.31, 0.072)}) {
    PlannerOptions paper = options_, condensed = options_;
    paper.transcription = Transcription::kPaper;
    condensed.transcription = Transcription::kCondensed;
    const Plan a = PlanPickupAndFlip(kitchen_.world, paper, kitchen_.burger, p_b, home);
    const Plan b = PlanPickupAndFlip(kitchen_.world, condensed, kitchen_.burger, p_b, home);
    ASSERT_TRUE(a.success) << a.message;
    ASSERT_TRUE(b.success) << b.message;
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (size_t k = 0; k < a.segments.size(); ++k) {
      const SolveResult& ra = a.segments[k].result;
      const SolveResult& rb = b.segments[k].result;
      const std::string what = a.segments[k].name + " at " + std::to_string(p_b.x()) + ", " + std::to_string(p_b.y());
      EXPECT_NEAR(rb.cost, ra.cost, 2e-3 * ra.cost) << what;
      EXPECT_NEAR(rb.trajectory.T, ra.trajectory.T, 0.01) << what;
      EXPECT_LT((rb.trajectory.q - ra.trajectory.q).cwiseAbs().maxCoeff(), 0.02) << what;
      EXPECT_LT((rb.trajectory.u - ra.trajectory.u).cwiseAbs().maxCoeff(), 2.0) << what;
      // The condensed plan is the polynomial itself: its nodes are P(t_i).
      const NodeTrajectory& t = rb.trajectory;
      for (int i = 0; i < t.num_nodes(); ++i) {
        const BernsteinBasis B = EvaluateBernstein(static_cast<double>(i) / (t.num_nodes() - 1));
        for (int j = 0; j < kNumJoints; ++j) {
          double P = 0, dP = 0;
          for (int c = 0; c < kBezierCoeffs; ++c) {
            P += t.alpha(c, j) * B.b[c];
            dP += t.alpha(c, j) * B.db[c];
          }
          ASSERT_NEAR(t.q(i, j), P, 1e-12) << what;
          ASSERT_NEAR(t.qd(i, j), dP / t.T, 1e-10) << what;
        }
      }
    }
  }
}

// Screening changes what Ipopt sees, not the answer: the screened solve ends
// where the full one does, and every row holds at its solution. With the
// default distance every segment's solve leaves rows out; with distance 0
// (the equality rows and the ones violated at the guess alone) the first
// solution breaks rows it did not see, and the re-check adds them.
TEST_F(CondensedNlpTest, ScreenedSolveEndsWhereTheFullSolveDoes) {
  int rechecked = 0;
  for (const double distance : {SolverOptions{}.screen_distance, 0.0}) {
    for (SegmentProblem& p : AllProblems(/*moving_starts=*/false)) {
      const std::string what = p.spec.name + " at distance " + std::to_string(distance);
      CondensedNlp nlp(kitchen_.world.robot, p.spec);
      SolverOptions full, screened;
      screened.screen_rows = true;
      screened.screen_distance = distance;
      const SolveResult a = SolveSegment(&nlp, p.guess, full);
      const SolveResult b = SolveSegment(&nlp, p.guess, screened);
      ASSERT_TRUE(a.success) << what << ": " << a.message;
      ASSERT_TRUE(b.success) << what << ": " << b.message;
      EXPECT_LT(b.max_violation, 1e-5) << what << ": " << b.worst_group;
      // The flip is not convex: the screened path may end in a neighbouring
      // local optimum (0.06 % apart at distance 0). Either way its end must be
      // a solution of the whole problem: the full NLP, started there with its
      // multipliers, stays there.
      if (std::abs(b.cost - a.cost) > 1e-5 * a.cost) {
        EXPECT_NEAR(b.cost, a.cost, 2e-3 * a.cost) << what;
        const SolveResult c = SolveSegment(&nlp, b.trajectory, full, &b.multipliers);
        ASSERT_TRUE(c.success) << what << ": " << c.message;
        EXPECT_NEAR(c.cost, b.cost, 1e-5 * b.cost) << what;
        EXPECT_LE(c.iterations, 5) << what;
      }
      EXPECT_EQ(b.multipliers.lambda.size(), static_cast<size_t>(nlp.num_constraints())) << what;
      EXPECT_GE(b.screening_rounds, 1) << what;
      if (distance > 0) {
        EXPECT_LT(b.screened_rows, nlp.num_constraints()) << what;
      }
      if (distance == 0 && b.screening_rounds >= 2) ++rechecked;
    }
  }
  EXPECT_GE(rechecked, 2) << "no segment needed the re-check: the test would not see it fail";
}

// A transcription that notes where its Jacobian is asked for.
class JacobianPoints final : public SegmentTranscription {
 public:
  explicit JacobianPoints(SegmentTranscription* nlp) : nlp_(nlp) {}
  int num_vars() const override { return nlp_->num_vars(); }
  int num_constraints() const override { return nlp_->num_constraints(); }
  int jacobian_nonzeros() const override { return nlp_->jacobian_nonzeros(); }
  int hessian_nonzeros() const override { return nlp_->hessian_nonzeros(); }
  const SegmentSpec& spec() const override { return nlp_->spec(); }
  const std::vector<RowInfo>& row_info() const override { return nlp_->row_info(); }
  void VariableBounds(double* lo, double* hi) const override { nlp_->VariableBounds(lo, hi); }
  void ConstraintBounds(double* lo, double* hi) const override { nlp_->ConstraintBounds(lo, hi); }
  void JacobianStructure(int* rows, int* cols) const override { nlp_->JacobianStructure(rows, cols); }
  void HessianStructure(int* rows, int* cols) const override { nlp_->HessianStructure(rows, cols); }
  double Cost(const double* x) override { return nlp_->Cost(x); }
  void CostGradient(const double* x, double* grad) override { nlp_->CostGradient(x, grad); }
  void Constraints(const double* x, double* g) override { nlp_->Constraints(x, g); }
  void JacobianValues(const double* x, double* values) override {
    points.emplace_back(x, x + num_vars());
    nlp_->JacobianValues(x, values);
  }
  void HessianValues(const double* x, double sigma, const double* lambda, double* values) override {
    nlp_->HessianValues(x, sigma, lambda, values);
  }
  void Pack(const NodeTrajectory& traj, double* x) const override { nlp_->Pack(traj, x); }
  NodeTrajectory Unpack(const double* x) override { return nlp_->Unpack(x); }
  std::vector<std::pair<std::string, std::string>> IpoptOptions() const override { return nlp_->IpoptOptions(); }

  std::vector<std::vector<double>> points;

 private:
  SegmentTranscription* nlp_;
};

// A screened solve moves its start off the variable bounds as Ipopt would,
// before it screens: Ipopt's first iterate is then the point the screening
// evaluated, to the bit, and the derivatives computed there serve it. From a
// start with T on its lower bound, cold and warm (Ipopt's pushes differ:
// 1e-2 and 1e-6).
TEST_F(CondensedNlpTest, ScreenedSolveStartsWhereItScreened) {
  for (SegmentProblem& p : AllProblems(/*moving_starts=*/false)) {
    CondensedNlp nlp(kitchen_.world.robot, p.spec);
    SolverOptions screened;
    screened.screen_rows = true;
    const SolveResult solved = SolveSegment(&nlp, p.guess, screened);
    ASSERT_TRUE(solved.success) << p.spec.name << ": " << solved.message;
    for (const bool warm : {false, true}) {
      const std::string what = p.spec.name + (warm ? " warm" : " cold");
      std::vector<double> x(nlp.num_vars());
      nlp.Pack(warm ? solved.trajectory : p.guess, x.data());
      x[CondensedNlp::T_index()] = p.spec.t_min_s;
      const NodeTrajectory start = nlp.Unpack(x.data());
      // Its first iterates are what counts here, not where they lead from
      // a start this contrived.
      SolverOptions first_steps = screened;
      first_steps.max_iterations = 2;
      JacobianPoints points(&nlp);
      SolveSegment(&points, start, first_steps, warm ? &solved.multipliers : nullptr);
      ASSERT_GE(points.points.size(), 2u) << what;
      const double T_screened = points.points[0][CondensedNlp::T_index()];
      EXPECT_GT(T_screened, p.spec.t_min_s) << what << ": the start was not moved off its bound";
      EXPECT_LT(T_screened, p.spec.t_min_s + (warm ? 1e-5 : 2e-2) * std::max(1.0, p.spec.t_min_s)) << what;
      EXPECT_EQ(points.points[1], points.points[0]) << what << ": Ipopt started elsewhere than the screening";
    }
  }
}

}  // namespace
}  // namespace spatula::planner
