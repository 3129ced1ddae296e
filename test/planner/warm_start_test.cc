// Warm starts from a neighbouring plan (SeedsOf, SolveProblem's seed): the
// same optimum as a cold start, fewer Ipopt iterations, and a seed that does
// not fit never costs a plan.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "planner/behaviors.h"
#include "planner/plan_library.h"
#include "planner/sequence_planner.h"
#include "test/planner/planner_fixture.h"

namespace spatula::planner {
namespace {

class WarmStartTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_NO_FATAL_FAILURE(kitchen_.Load()); }
  Plan PlanAt(const Eigen::Vector3d& p_b, const PlanSeeds* seeds = nullptr) const {
    return PlanPickupAndFlip(kitchen_.world, options_, kitchen_.burger, p_b,
                             SegmentStart{kitchen_.world.q_home, JointVec<double>::Zero()}, seeds);
  }
  static int Iterations(const Plan& plan) {
    int n = 0;
    for (const PlannedSegment& s : plan.segments) n += s.result.iterations;
    return n;
  }
  test::KitchenPlanner kitchen_;
  PlannerOptions options_;
};

TEST_F(WarmStartTest, FromANeighbourTheSameOptimumInFewerIterations) {
  const Eigen::Vector3d a(0.70, -0.15, 0.072), b(0.73, -0.12, 0.072);  // 4.2 cm apart
  const Plan from = PlanAt(a);
  ASSERT_TRUE(from.success) << from.message;
  const PlanSeeds seeds = SeedsOf(from);
  ASSERT_EQ(seeds.size(), from.segments.size());
  for (const SegmentSeed& s : seeds) {
    EXPECT_FALSE(s.multipliers.empty()) << s.name;
    EXPECT_EQ(s.multipliers.z_L.size(), s.multipliers.z_U.size()) << s.name;
  }
  const Plan cold = PlanAt(b);
  const Plan warm = PlanAt(b, &seeds);
  ASSERT_TRUE(cold.success) << cold.message;
  ASSERT_TRUE(warm.success) << warm.message;
  ASSERT_EQ(warm.segments.size(), cold.segments.size());
  for (size_t k = 0; k < warm.segments.size(); ++k) {
    const SolveResult& w = warm.segments[k].result;
    const SolveResult& c = cold.segments[k].result;
    std::printf("%-10s cold %3d it %.3f s cost %.6g | warm %3d it %.3f s cost %.6g%s\n", warm.segments[k].name.c_str(),
                c.iterations, c.solve_time_s, c.cost, w.iterations, w.solve_time_s, w.cost,
                w.warm_started ? "" : " (fell back cold)");
    // The same local optimum: costs within 0.5 %, end durations within 5 ms.
    EXPECT_NEAR(w.cost, c.cost, 5e-3 * std::abs(c.cost)) << warm.segments[k].name;
    EXPECT_NEAR(w.trajectory.T, c.trajectory.T, 5e-3) << warm.segments[k].name;
  }
  std::printf("total: cold %d iterations %.3f s, warm %d iterations %.3f s\n", Iterations(cold),
              cold.total_solve_time_s, Iterations(warm), warm.total_solve_time_s);
  EXPECT_LT(Iterations(warm), Iterations(cold));
}

TEST_F(WarmStartTest, AGuessOnDemandIsTheGuessMadeAtOnce) {
  const Eigen::Vector3d p_b(0.70, -0.15, 0.072);
  const std::vector<SegmentProblem> now = kitchen_.AllSegmentProblems(options_, p_b, /*moving_starts=*/true);
  ASSERT_EQ(now.size(), 5u);
  // The same problems, each from the start its eager twin had.
  std::vector<SegmentProblem> later;
  for (const SegmentProblem& p : now) {
    const SegmentStart s{p.spec.q_start, p.spec.qd_start};
    const std::string& name = p.spec.name;
    const GuessTiming t = GuessTiming::kOnDemand;
    const PlannerWorld& w = kitchen_.world;
    if (name == kGoTo) later.push_back(MakeGoToProblem(w, options_, kitchen_.burger, p_b, s, t));
    if (name == kScoop) later.push_back(MakeScoopProblem(w, options_, kitchen_.burger, p_b, s, t));
    if (name == kPickup) later.push_back(MakePickupProblem(w, options_, kitchen_.burger, p_b, s, t));
    if (name == kFlip) later.push_back(MakeFlipProblem(w, options_, kitchen_.burger, p_b, s, t));
    if (name == kTurnBack) later.push_back(MakeTurnBackProblem(w, options_, s, t));
  }
  ASSERT_EQ(later.size(), now.size());
  for (size_t k = 0; k < now.size(); ++k) {
    SCOPED_TRACE(now[k].spec.name);
    EXPECT_TRUE(now[k].has_guess);
    EXPECT_TRUE(later[k].ok);
    EXPECT_FALSE(later[k].has_guess);
    EXPECT_EQ(later[k].guess.num_nodes(), 0);
    ASSERT_TRUE(EnsureGuess(&later[k])) << later[k].message;
    EXPECT_TRUE(later[k].has_guess);
    EXPECT_EQ(later[k].guess.T, now[k].guess.T);
    EXPECT_EQ(later[k].guess.q, now[k].guess.q);
    EXPECT_EQ(later[k].guess.qd, now[k].guess.qd);
    EXPECT_EQ(later[k].q_goal, now[k].q_goal);
  }
}

TEST_F(WarmStartTest, AnUnreachablePoseFailsWhenItsGuessIsAskedFor) {
  const SegmentStart home{kitchen_.world.q_home, JointVec<double>::Zero()};
  SitePoseTarget far;
  far.p_WS = Eigen::Vector3d(3.0, 0.0, 0.5);  // metres beyond the arm's reach
  const SegmentProblem now = MakeTranslateProblem(kitchen_.world, options_, home, far);
  EXPECT_FALSE(now.ok);
  SegmentProblem later = MakeTranslateProblem(kitchen_.world, options_, home, far, GuessTiming::kOnDemand);
  EXPECT_TRUE(later.ok);  // the spec is built; no IK has run
  EXPECT_FALSE(EnsureGuess(&later));
  EXPECT_FALSE(later.ok);
  EXPECT_EQ(later.message, now.message);
  // And solving it says so, as for the eager problem.
  const PlannedSegment seg = SolveProblem(kitchen_.world, options_,
                                          MakeTranslateProblem(kitchen_.world, options_, home, far,
                                                               GuessTiming::kOnDemand));
  EXPECT_FALSE(seg.result.success);
  EXPECT_EQ(seg.message, now.message);
}

TEST_F(WarmStartTest, AWarmChainMakesNoGuessUnlessAWarmSolveFails) {
  const Eigen::Vector3d p_b(0.70, -0.15, 0.072);
  const Plan from = PlanAt(p_b);
  ASSERT_TRUE(from.success) << from.message;
  const PlanSeeds seeds = SeedsOf(from);
  int made = 0;
  std::vector<SegmentBuilder> builders = PickupBuilders(kitchen_.world, options_, kitchen_.burger, p_b);
  for (SegmentBuilder& b : builders) {
    b = [inner = b, &made](const SegmentStart& s, GuessTiming t) {
      SegmentProblem p = inner(s, t);
      p.make_guess = [guess = p.make_guess, &made](SegmentProblem* q) {
        ++made;
        return guess(q);
      };
      if (t == GuessTiming::kNow) {  // made inside, uncounted: make it again, counted
        p.has_guess = false;
        EnsureGuess(&p);
      }
      return p;
    };
  }
  SegmentStart s{kitchen_.world.q_home, JointVec<double>::Zero()};
  Plan warm;
  ASSERT_TRUE(SolveChain(kitchen_.world, options_, builders, &s, &warm, &seeds)) << warm.message;
  for (const PlannedSegment& seg : warm.segments) EXPECT_TRUE(seg.result.warm_started) << seg.name;
  EXPECT_EQ(made, 0);
  // Without seeds every segment makes its guess.
  s = SegmentStart{kitchen_.world.q_home, JointVec<double>::Zero()};
  Plan cold;
  ASSERT_TRUE(SolveChain(kitchen_.world, options_, builders, &s, &cold)) << cold.message;
  EXPECT_EQ(made, 3);
}

TEST_F(WarmStartTest, ASeedOfAnotherSegmentOrSizeIsIgnored) {
  const Eigen::Vector3d a(0.70, -0.15, 0.072);
  const Plan from = PlanAt(a);
  ASSERT_TRUE(from.success) << from.message;
  PlanSeeds seeds = SeedsOf(from);
  std::swap(seeds[0], seeds[1]);         // names do not match their segments
  seeds[2].multipliers.lambda.pop_back();  // sizes do not match
  const Plan plan = PlanAt(a, &seeds);
  ASSERT_TRUE(plan.success) << plan.message;
  for (int k = 0; k < 3; ++k) EXPECT_FALSE(plan.segments[k].result.warm_started) << plan.segments[k].name;
  EXPECT_TRUE(plan.segments[3].result.warm_started);
  // Cold where the seeds did not fit: the same plan as without them.
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(plan.segments[k].result.iterations, from.segments[k].result.iterations) << plan.segments[k].name;
  }
}

// A small library (four plans), written, read back and used.
class PlanLibraryTest : public WarmStartTest {
 protected:
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(WarmStartTest::SetUp());
    dir_ = std::filesystem::temp_directory_path() /
           ("spatula_plan_library_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(PlanLibraryTest, TheGridCoversTheGrillInsideItsRegion) {
  const PlannerWorld& w = kitchen_.world;
  const std::vector<Eigen::Vector3d> grid = LibraryGrid(w, 0.05, 0.0);
  ASSERT_FALSE(grid.empty());
  for (const Eigen::Vector3d& p : grid) {
    EXPECT_GE(p.x(), w.grill_x_range_m[0] - 1e-12);
    EXPECT_LE(p.x(), w.grill_x_range_m[1] + 1e-12);
    EXPECT_GE(p.y(), w.grill_y_range_m[0] - 1e-12);
    EXPECT_LE(p.y(), w.grill_y_range_m[1] + 1e-12);
    EXPECT_EQ(p.z(), w.grill_height_m);
  }
  // Every point of the region is within half a diagonal step of a grid point
  // (a corner: one step's margin at most, as the grid is centred).
  PlanLibrary library;
  for (const Eigen::Vector3d& p : grid) library.plans.push_back(LibraryPlan{p, {}, {}});
  for (double x : {w.grill_x_range_m[0], w.grill_x_range_m[1]}) {
    for (double y : {w.grill_y_range_m[0], w.grill_y_range_m[1]}) {
      EXPECT_NE(library.Nearest(Eigen::Vector3d(x, y, 0), 0.05 * std::sqrt(2.0)), nullptr) << x << ", " << y;
    }
  }
  EXPECT_TRUE(LibraryGrid(w, 0.0, 0.0).empty());
  EXPECT_TRUE(LibraryGrid(w, 0.05, 10.0).empty());
}

TEST_F(PlanLibraryTest, WrittenReadBackCurrentAndUsed) {
  const std::vector<Eigen::Vector3d> at = {{0.70, -0.15, 0.072}, {0.80, -0.15, 0.072}};
  std::vector<std::string> failed;
  const PlanLibrary built = BuildPlanLibrary(kitchen_.world, options_, kitchen_.burger, at, &failed);
  ASSERT_EQ(built.plans.size(), 2u) << (failed.empty() ? "" : failed.front());
  const std::string path = (dir_ / "library.cbor").string();
  std::string error;
  ASSERT_TRUE(WritePlanLibrary(path, built, &error)) << error;
  PlanLibrary read;
  ASSERT_TRUE(ReadPlanLibrary(path, &read, &error)) << error;
  ASSERT_EQ(read.plans.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(read.plans[i].p_b_W, built.plans[i].p_b_W);
    EXPECT_EQ(read.plans[i].costs, built.plans[i].costs);
    ASSERT_EQ(read.plans[i].seeds.size(), built.plans[i].seeds.size());
    for (size_t k = 0; k < read.plans[i].seeds.size(); ++k) {
      const SegmentSeed &r = read.plans[i].seeds[k], &b = built.plans[i].seeds[k];
      EXPECT_EQ(r.name, b.name);
      EXPECT_EQ(r.trajectory.q, b.trajectory.q);  // CBOR keeps doubles exactly
      EXPECT_EQ(r.trajectory.u, b.trajectory.u);
      EXPECT_EQ(r.trajectory.alpha, b.trajectory.alpha);
      EXPECT_EQ(r.trajectory.T, b.trajectory.T);
      EXPECT_EQ(r.multipliers.lambda, b.multipliers.lambda);
      EXPECT_EQ(r.multipliers.z_U, b.multipliers.z_U);
    }
  }
  std::string why;
  EXPECT_TRUE(PlanLibraryIsCurrent(read, kitchen_.world, options_, kitchen_.burger, &why)) << why;
  // Built for another cost, it is not current for this one.
  PlannerOptions paper = options_;
  paper.cost = CostModel::kPaper;
  EXPECT_FALSE(PlanLibraryIsCurrent(read, kitchen_.world, paper, kitchen_.burger, &why));
  std::printf("with the paper's cost: %s\n", why.c_str());
  // Used: the nearest plan seeds a plan 3 cm away; far away, cold.
  const Eigen::Vector3d near(0.77, -0.13, 0.072);
  int seed_plans = -1;
  const Plan warm = PlanPickupAndFlipFromLibrary(kitchen_.world, options_, kitchen_.burger, near,
                                                 SegmentStart{kitchen_.world.q_home, JointVec<double>::Zero()}, &read,
                                                 kDefaultLibraryReachM, &seed_plans);
  ASSERT_TRUE(warm.success) << warm.message;
  for (const PlannedSegment& s : warm.segments) EXPECT_TRUE(s.result.warm_started) << s.name;
  EXPECT_EQ(seed_plans, 1);  // two plans make no grid cell: the nearest
  const Plan far = PlanPickupAndFlipFromLibrary(kitchen_.world, options_, kitchen_.burger,
                                                Eigen::Vector3d(0.70, 0.15, 0.072),
                                                SegmentStart{kitchen_.world.q_home, JointVec<double>::Zero()}, &read,
                                                kDefaultLibraryReachM, &seed_plans);
  ASSERT_TRUE(far.success) << far.message;
  for (const PlannedSegment& s : far.segments) EXPECT_FALSE(s.result.warm_started) << s.name;
  EXPECT_EQ(seed_plans, 0);
  // From another start, cold too: the seeds are plans from home.
  SegmentStart elsewhere{kitchen_.world.q_home, JointVec<double>::Zero()};
  elsewhere.q[0] += 0.1;
  seed_plans = -1;
  const Plan other = PlanPickupAndFlipFromLibrary(kitchen_.world, options_, kitchen_.burger, near, elsewhere, &read,
                                                  kDefaultLibraryReachM, &seed_plans);
  ASSERT_FALSE(other.segments.empty());
  EXPECT_EQ(seed_plans, 0);
  EXPECT_FALSE(other.segments.front().result.warm_started);
}

TEST_F(PlanLibraryTest, ABadFileIsRefusedWithItsPathAndNothingIsKept) {
  std::string error;
  PlanLibrary library;
  library.plans.resize(1);
  EXPECT_FALSE(ReadPlanLibrary((dir_ / "missing.cbor").string(), &library, &error));
  EXPECT_NE(error.find("missing.cbor"), std::string::npos) << error;
  EXPECT_TRUE(library.plans.empty());
  const std::string path = (dir_ / "bad.cbor").string();
  auto write = [&](const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
  };
  write("not cbor at all");
  EXPECT_FALSE(ReadPlanLibrary(path, &library, &error));
  EXPECT_NE(error.find("bad.cbor"), std::string::npos) << error;
  // A real library, cut short and then with a field of the wrong shape.
  const PlanLibrary built = BuildPlanLibrary(kitchen_.world, options_, kitchen_.burger, {{0.70, -0.15, 0.072}});
  ASSERT_TRUE(WritePlanLibrary(path, built, &error)) << error;
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  write(bytes.substr(0, bytes.size() / 2));
  EXPECT_FALSE(ReadPlanLibrary(path, &library, &error));
  EXPECT_TRUE(library.plans.empty());
  PlanLibrary wrong = built;
  wrong.plans[0].seeds[0].trajectory.q.conservativeResize(5, kNumJoints);  // not num_nodes rows
  ASSERT_TRUE(WritePlanLibrary(path, wrong, &error)) << error;
  EXPECT_FALSE(ReadPlanLibrary(path, &library, &error));
  EXPECT_NE(error.find("plans[0].segments[0]"), std::string::npos) << error;
  EXPECT_TRUE(library.plans.empty());
}

// SeedsFor on a library of made-up plans (no solving): inside a full grid
// cell the trajectories are the bilinear blend of its four corners and the
// multipliers the nearest corner's; anywhere else the nearest plan's seeds.
namespace {
LibraryPlan MadeUpPlan(double x, double y, int num_nodes = 3, int num_rows = 2) {
  LibraryPlan plan;
  plan.p_b_W = Eigen::Vector3d(x, y, 0.072);
  SegmentSeed seed;
  seed.name = "go_to";
  NodeTrajectory& t = seed.trajectory;
  // Each value linear in x and y with its own slopes, so that a bilinear
  // blend reproduces it exactly.
  const double v = 1 + 2 * x - 3 * y;
  t.q.setConstant(num_nodes, kNumJoints, v);
  t.qd.setConstant(num_nodes, kNumJoints, 2 * v);
  t.qdd.setConstant(num_nodes, kNumJoints, 3 * v);
  t.u.setConstant(num_nodes, kNumJoints, 4 * v);
  t.alpha.setConstant(5 * v);
  t.T = 0.5 + x + y;
  seed.multipliers.lambda.assign(num_rows, 100 * x + y);
  seed.multipliers.z_L.assign(1, x);
  seed.multipliers.z_U.assign(1, y);
  plan.seeds = {seed};
  return plan;
}
}  // namespace

TEST(PlanLibrarySeeds, ACellBlendsItsCornersAndElsewhereTheNearestPlanIsTaken) {
  PlanLibrary library;
  for (double x : {0.60, 0.65, 0.70}) {
    for (double y : {-0.10, -0.05}) library.plans.push_back(MadeUpPlan(x, y));
  }
  int corners = -1;
  // Inside the cell (0.65..0.70) x (-0.10..-0.05), nearest corner (0.70, -0.10).
  const Eigen::Vector3d p(0.69, -0.09, 0.072);
  PlanSeeds seeds = library.SeedsFor(p, 0.1, &corners);
  EXPECT_EQ(corners, 4);
  ASSERT_EQ(seeds.size(), 1u);
  const double v = 1 + 2 * p.x() - 3 * p.y();
  const NodeTrajectory& t = seeds[0].trajectory;
  EXPECT_EQ(seeds[0].name, "go_to");
  EXPECT_NEAR(t.q(1, 2), v, 1e-12);
  EXPECT_NEAR(t.qd(0, 5), 2 * v, 1e-12);
  EXPECT_NEAR(t.qdd(2, 0), 3 * v, 1e-12);
  EXPECT_NEAR(t.u(1, 1), 4 * v, 1e-12);
  EXPECT_NEAR(t.alpha(6, 3), 5 * v, 1e-12);
  EXPECT_NEAR(t.T, 0.5 + p.x() + p.y(), 1e-12);
  EXPECT_NEAR(seeds[0].multipliers.lambda[1], 100 * 0.70 - 0.10, 1e-12);
  EXPECT_NEAR(seeds[0].multipliers.z_L[0], 0.70, 1e-12);
  EXPECT_NEAR(seeds[0].multipliers.z_U[0], -0.10, 1e-12);

  // On a grid point: that plan, whole, as the far corner of the cell below
  // it; on the grid's lower edge, as the nearest plan.
  seeds = library.SeedsFor(Eigen::Vector3d(0.65, -0.05, 0.072), 0.1, &corners);
  EXPECT_EQ(corners, 4);
  EXPECT_NEAR(seeds[0].trajectory.T, 0.5 + 0.65 - 0.05, 1e-12);
  EXPECT_NEAR(seeds[0].multipliers.lambda[0], 100 * 0.65 - 0.05, 1e-12);
  seeds = library.SeedsFor(Eigen::Vector3d(0.65, -0.10, 0.072), 0.1, &corners);
  EXPECT_EQ(corners, 1);
  EXPECT_NEAR(seeds[0].trajectory.T, 0.5 + 0.65 - 0.10, 1e-12);

  // Outside every cell (beyond the grid's last row): the nearest plan.
  seeds = library.SeedsFor(Eigen::Vector3d(0.66, -0.02, 0.072), 0.1, &corners);
  EXPECT_EQ(corners, 1);
  ASSERT_EQ(seeds.size(), 1u);
  EXPECT_NEAR(seeds[0].trajectory.T, 0.5 + 0.65 - 0.05, 1e-12);

  // A corner out of reach: the nearest plan within it.
  seeds = library.SeedsFor(p, 0.03, &corners);
  EXPECT_EQ(corners, 1);
  EXPECT_NEAR(seeds[0].trajectory.T, 0.5 + 0.70 - 0.10, 1e-12);

  // Nothing within reach: no seeds.
  EXPECT_TRUE(library.SeedsFor(Eigen::Vector3d(0.9, 0.3, 0.072), 0.1, &corners).empty());
  EXPECT_EQ(corners, 0);

  // A corner of another shape (more rows): not blended.
  for (LibraryPlan& plan : library.plans) {
    if (std::abs(plan.p_b_W.x() - 0.65) < 1e-9 && std::abs(plan.p_b_W.y() + 0.05) < 1e-9) {
      plan = MadeUpPlan(0.65, -0.05, 3, 3);
    }
  }
  seeds = library.SeedsFor(p, 0.1, &corners);
  EXPECT_EQ(corners, 1);
  EXPECT_NEAR(seeds[0].trajectory.T, 0.5 + 0.70 - 0.10, 1e-12);
}

}  // namespace
}  // namespace spatula::planner
