#include "planner/dense_kkt.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/behaviors.h"
#include "planner/condensed_nlp.h"
#include "planner/ipopt_solver.h"
#include "planner/segment_nlp.h"
#include "test/planner/planner_fixture.h"

namespace spatula::planner {
namespace {

// The dense KKT solver against MUMPS on the same NLPs: the solver changes
// how each Newton step's linear system is solved, not the step, so Ipopt
// must take the same iterations to the same optimum.
class DenseKktTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!DenseKktAvailable()) GTEST_SKIP() << "this build has no dense KKT solver (Ipopt is not 3.11.9)";
    ASSERT_NO_FATAL_FAILURE(kitchen_.Load());
  }

  std::vector<SegmentProblem> AllProblems(const Eigen::Vector3d& p_b, bool moving_starts = true) {
    return kitchen_.AllSegmentProblems(options_, p_b, moving_starts);
  }

  test::KitchenPlanner kitchen_;
  PlannerOptions options_;
};

TEST_F(DenseKktTest, TakesMumpsStepsToMumpsOptimumOnEveryCondensedSegment) {
  int compared = 0;
  for (const Eigen::Vector3d& p_b : {Eigen::Vector3d(0.75, 0.0, 0.072), Eigen::Vector3d(0.66, -0.31, 0.072)}) {
    for (SegmentProblem& p : AllProblems(p_b)) {
      for (const bool screened : {false, true}) {
        CondensedNlp nlp(kitchen_.world.robot, p.spec);
        SolverOptions mumps = options_.solver, dense = options_.solver;
        mumps.linear_solver = LinearSolver::kMumps;
        dense.linear_solver = LinearSolver::kDense;
        mumps.screen_rows = dense.screen_rows = screened;
        // The condensed NLPs' kappa_d 0 (CondensedNlp::IpoptOptions) leaves
        // the flip's iterations more sensitive to round-off: MUMPS and the
        // dense solve then part after a few dozen iterations (40 and 42 at
        // 0.66, -0.31). Ipopt's default damping keeps the two in step, which
        // is what this test is about.
        mumps.ipopt = dense.ipopt = {{"kappa_d", "1e-5"}};
        const SolveResult a = SolveSegment(&nlp, p.guess, mumps);
        const SolveResult b = SolveSegment(&nlp, p.guess, dense);
        const std::string what = p.spec.name + " at " + std::to_string(p_b.x()) + ", " + std::to_string(p_b.y()) +
                                 (screened ? ", screened" : ", every row");
        ASSERT_TRUE(a.success) << what << ": " << a.message;
        ASSERT_TRUE(b.success) << what << ": " << b.message;
        EXPECT_FALSE(a.dense_kkt) << what;
        EXPECT_TRUE(b.dense_kkt) << what;
        // The same steps: the same number of them. The flip's reduced
        // Hessian is indefinite where the landing aim bites, so Ipopt
        // corrects the inertia there, and the dense solver must count it as
        // MUMPS does. Screened, the flip's re-check of the rows left out can
        // decide differently on a row at its bound to round-off, and the
        // solves part there (48 and 39 iterations at 0.75, 0; 43 and 47 at
        // 0.66, -0.31): the same optimum, in about as many iterations.
        if (screened && p.spec.name == kFlip) {
          EXPECT_NEAR(b.iterations, a.iterations, 0.3 * a.iterations) << what;
        } else {
          EXPECT_EQ(b.iterations, a.iterations) << what;
        }
        EXPECT_NEAR(b.cost, a.cost, 1e-6 * a.cost) << what;
        EXPECT_LT((b.trajectory.q - a.trajectory.q).cwiseAbs().maxCoeff(), 1e-4) << what;
        EXPECT_NEAR(b.trajectory.T, a.trajectory.T, 1e-5) << what;
        EXPECT_LT(b.max_violation, 1e-5) << what << ": " << b.worst_group;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 20);
}

// The restoration phase hands the solver other diagonals (D_c and D_d, the
// eliminated p and n variables' terms): a flip screened to its equality
// rows alone breaks the friction cone at its first solution, and the
// re-solve with those rows added starts infeasible and restores. With the
// signs of D_c and D_d wrong, the inertia was wrong there and this solve
// failed (Restoration_Failed) where MUMPS's succeeds.
TEST_F(DenseKktTest, RestoresFeasibilityAsMumpsDoes) {
  // At this Table I location the flip's solve from the rows active at its
  // guess alone leaves rows violated, and the solve with them added starts
  // infeasible and restores.
  SegmentProblem p = AllProblems(Eigen::Vector3d(0.84, 0.12, 0.072), /*moving_starts=*/false)[3];
  ASSERT_EQ(p.spec.name, kFlip);
  CondensedNlp nlp(kitchen_.world.robot, p.spec);
  SolverOptions mumps = options_.solver, dense = options_.solver;
  mumps.linear_solver = LinearSolver::kMumps;
  dense.linear_solver = LinearSolver::kDense;
  mumps.screen_rows = dense.screen_rows = true;
  mumps.screen_distance = dense.screen_distance = 0;
  const SolveResult a = SolveSegment(&nlp, p.guess, mumps);
  const SolveResult b = SolveSegment(&nlp, p.guess, dense);
  ASSERT_TRUE(a.success) << a.message;
  ASSERT_TRUE(b.success) << b.message;
  EXPECT_GE(b.screening_rounds, 2) << "the re-check added no row";
  EXPECT_GT(b.restoration_iterations, 0) << "no restoration to test";
  EXPECT_GT(a.restoration_iterations, 0);
  EXPECT_NEAR(b.cost, a.cost, 1e-5 * a.cost);
  EXPECT_LT(b.max_violation, 1e-5) << b.worst_group;
}

TEST_F(DenseKktTest, AutoIsDenseForTheCondensedNlpAndMumpsForThePapers) {
  SegmentProblem p = AllProblems(Eigen::Vector3d(0.75, 0.0, 0.072))[1];  // the scoop
  SolverOptions automatic = options_.solver;
  ASSERT_EQ(automatic.linear_solver, LinearSolver::kAuto) << "the default";
  CondensedNlp condensed(kitchen_.world.robot, p.spec);
  const SolveResult a = SolveSegment(&condensed, p.guess, automatic);
  ASSERT_TRUE(a.success) << a.message;
  EXPECT_TRUE(a.dense_kkt);

  SegmentNlp paper(kitchen_.world.robot, p.spec);
  ASSERT_GT(paper.num_vars(), kDenseKktMaxVars);
  const SolveResult b = SolveSegment(&paper, p.guess, automatic);
  ASSERT_TRUE(b.success) << b.message;
  EXPECT_FALSE(b.dense_kkt);
  EXPECT_NEAR(b.cost, a.cost, 2e-3 * a.cost);

  // Asked for by name, it refuses an NLP too large for it, saying why.
  SolverOptions dense = automatic;
  dense.linear_solver = LinearSolver::kDense;
  const SolveResult c = SolveSegment(&paper, p.guess, dense);
  EXPECT_FALSE(c.success);
  EXPECT_NE(c.message.find("at most " + std::to_string(kDenseKktMaxVars) + " variables"), std::string::npos)
      << c.message;
}

TEST_F(DenseKktTest, AnIpoptLinearSolverOptionWins) {
  SegmentProblem p = AllProblems(Eigen::Vector3d(0.75, 0.0, 0.072))[0];  // go_to
  CondensedNlp nlp(kitchen_.world.robot, p.spec);
  SolverOptions options = options_.solver;
  options.ipopt = {{"linear_solver", "mumps"}};
  const SolveResult r = SolveSegment(&nlp, p.guess, options);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_FALSE(r.dense_kkt);
}

TEST(LinearSolverNames, ParseTheirOwnNamesOnly) {
  for (LinearSolver s : {LinearSolver::kMumps, LinearSolver::kDense, LinearSolver::kAuto}) {
    LinearSolver parsed = LinearSolver::kMumps;
    ASSERT_TRUE(ParseLinearSolver(LinearSolverName(s), &parsed));
    EXPECT_EQ(parsed, s);
  }
  LinearSolver parsed = LinearSolver::kAuto;
  EXPECT_FALSE(ParseLinearSolver("ma27", &parsed));
  EXPECT_FALSE(ParseLinearSolver("", &parsed));
  EXPECT_EQ(parsed, LinearSolver::kAuto);
}

}  // namespace
}  // namespace spatula::planner
