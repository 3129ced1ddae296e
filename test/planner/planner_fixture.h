#pragma once

// The kitchen world as the planner sees it, for planner tests.

#include <string>

#include <gtest/gtest.h>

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
};

}  // namespace spatula::test
