#pragma once

// The kitchen world as the planner sees it, for planner tests.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/behaviors.h"
#include "planner/world.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "trials/planner_world.h"
#include "test/test_models.h"

namespace spatula::test {

struct KitchenPlanner {
  sim::ModelPtr model;
  sim::KitchenLayout layout;
  planner::PlannerWorld world;
  planner::BurgerParams burger;

  /// Loads sim/models/kitchen.xml; fails the test (ASSERT) on error.
  void Load() {
    std::string error;
    model = sim::LoadModelFromFile(KitchenModelPath(), &error);
    ASSERT_NE(model, nullptr) << error;
    ASSERT_TRUE(sim::ResolveKitchenLayout(model.get(), KitchenModelPath(), &layout, &error)) << error;
    ASSERT_TRUE(trials::MakePlannerWorld(model.get(), layout, &world, &error)) << error;
    burger = trials::BurgerParamsFromModel(model.get());
  }

  /// Every behaviour's problem at `p_b`, each starting where the previous
  /// one's end pose is (by IK); with `moving_starts`, the scoop and the flip
  /// start with a joint velocity, so that alpha_1's dependence on T is
  /// exercised. Expects (EXPECT) every problem to have a guess.
  std::vector<planner::SegmentProblem> AllSegmentProblems(const planner::PlannerOptions& options,
                                                          const Eigen::Vector3d& p_b, bool moving_starts) const {
    std::vector<planner::SegmentProblem> problems;
    planner::SegmentStart s{world.q_home, planner::JointVec<double>::Zero()};
    problems.push_back(planner::MakeGoToProblem(world, options, burger, p_b, s));
    s.q = problems.back().q_goal;
    if (moving_starts) s.qd << 0.05, -0.1, 0.08, 0.2, -0.15, 0.1;
    problems.push_back(planner::MakeScoopProblem(world, options, burger, p_b, s));
    s.q = problems.back().q_goal;
    s.qd.setZero();
    problems.push_back(planner::MakePickupProblem(world, options, burger, p_b, s));
    s.q = problems.back().q_goal;
    if (moving_starts) s.qd << -0.05, 0.1, 0.05, -0.1, 0.1, 0.2;
    problems.push_back(planner::MakeFlipProblem(world, options, burger, p_b, s));
    s.q = problems.back().q_goal;
    s.qd.setZero();
    problems.push_back(planner::MakeTurnBackProblem(world, options, s));
    for (const planner::SegmentProblem& p : problems) EXPECT_TRUE(p.ok) << p.spec.name << ": " << p.message;
    return problems;
  }
};

}  // namespace spatula::test
