// The planner's world comes from the MJCF alone: the grill ranges where a
// burger may lie, Constraint 1's box, the limits. Nothing else holds a copy.
#include "trials/planner_world.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/demand.h"
#include "planner/sequence_planner.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "test/test_models.h"

namespace spatula::trials {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// The ranges are sums of a few MJCF decimals: exact to a few ulps.
constexpr double kTolM = 1e-12;

std::string KitchenXml() {
  std::ifstream in(test::KitchenModelPath());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  SPATULA_DEMAND(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The world of an MJCF text; fails the test on error.
struct World {
  sim::ModelPtr model;
  sim::KitchenLayout layout;
  planner::PlannerWorld world;
  std::string error;
  bool ok = false;
};
World Load(const std::string& xml) {
  World w;
  // The kitchen's texture files lie beside it.
  w.model = sim::LoadModelFromString(xml, &w.error, std::filesystem::path(test::KitchenModelPath()).parent_path().string());
  if (!w.model) return w;
  if (!sim::ResolveKitchenLayout(w.model.get(), "kitchen.xml", &w.layout, &w.error)) return w;
  w.ok = MakePlannerWorld(w.model.get(), w.layout, &w.world, &w.error);
  return w;
}

// A custom numeric's values, read straight from the mjModel.
std::vector<double> Numeric(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  SPATULA_DEMAND(id >= 0);
  return std::vector<double>(m->numeric_data + m->numeric_adr[id],
                             m->numeric_data + m->numeric_adr[id] + m->numeric_size[id]);
}

TEST(PlannerWorldTest, GrillRangesAndWorkspaceBoxAreTheModelsOwn) {
  const World k = Load(KitchenXml());
  ASSERT_TRUE(k.ok) << k.error;
  const mjModel* m = k.model.get();
  // The kitchen's grill is wider than the arm's reach: the reach decides.
  const std::vector<double> reach_x = Numeric(m, "grill_reach_x"), reach_y = Numeric(m, "grill_reach_y");
  EXPECT_EQ(k.world.grill_x_range_m[0], reach_x[0]);
  EXPECT_EQ(k.world.grill_x_range_m[1], reach_x[1]);
  EXPECT_EQ(k.world.grill_y_range_m[0], reach_y[0]);
  EXPECT_EQ(k.world.grill_y_range_m[1], reach_y[1]);
  // Which are the values the planner has always used.
  EXPECT_EQ(k.world.grill_x_range_m, Eigen::Vector2d(0.55, 0.95));
  EXPECT_EQ(k.world.grill_y_range_m, Eigen::Vector2d(-0.55, 0.25));
  // And lie on the grill geom's top face, a burger's radius and the margin in.
  const int g = mj_name2id(m, mjOBJ_GEOM, "grill");
  const double inset = 0.5 * Numeric(m, "burger_diameter")[0] + Numeric(m, "grill_edge_margin")[0];
  EXPECT_GE(k.world.grill_x_range_m[0], m->geom_pos[3 * g] - m->geom_size[3 * g] + inset);
  EXPECT_LE(k.world.grill_x_range_m[1], m->geom_pos[3 * g] + m->geom_size[3 * g] - inset);
  EXPECT_GE(k.world.grill_y_range_m[0], m->geom_pos[3 * g + 1] - m->geom_size[3 * g + 1] + inset);
  EXPECT_LE(k.world.grill_y_range_m[1], m->geom_pos[3 * g + 1] + m->geom_size[3 * g + 1] - inset);
  // Constraint 1's box.
  const std::vector<double> lower = Numeric(m, "workspace_lower"), upper = Numeric(m, "workspace_upper");
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(k.world.site_lower_m[i], lower[i]) << i;
    EXPECT_EQ(k.world.site_upper_m[i], upper[i]) << i;
  }
  std::string error;
  EXPECT_TRUE(k.world.IsValid(&error)) << error;
}

TEST(PlannerWorldTest, ASmallerGrillNarrowsWhereABurgerMayLie) {
  // Grill x in [0.55, 0.95], y in [-0.45, 0.15]; a 5 cm radius and the 1 cm
  // margin in from there, inside the reach.
  const World k = Load(Replace(KitchenXml(), R"(size="0.30 0.50 0.036")", R"(size="0.20 0.30 0.036")"));
  ASSERT_TRUE(k.ok) << k.error;
  EXPECT_NEAR(k.world.grill_x_range_m[0], 0.61, kTolM);
  EXPECT_NEAR(k.world.grill_x_range_m[1], 0.89, kTolM);
  EXPECT_NEAR(k.world.grill_y_range_m[0], -0.39, kTolM);
  EXPECT_NEAR(k.world.grill_y_range_m[1], 0.09, kTolM);
  // A burger the kitchen's planner accepts is now off this grill.
  std::string error;
  EXPECT_FALSE(planner::ValidateBurgerLocation(k.world, Eigen::Vector3d(0.58, 0, 0.072), &error));
  EXPECT_THAT(error, HasSubstr("burger location x = 0.58 m is outside the grill [0.61, 0.89] m"));
}

TEST(PlannerWorldTest, TheReachAndTheWorkspaceBoxAreReadFromTheModel) {
  std::string xml = Replace(KitchenXml(), R"(name="grill_reach_y" data="-0.55 0.25")",
                            R"(name="grill_reach_y" data="-0.3 0.1")");
  xml = Replace(xml, R"(name="workspace_upper" data="1.05 0.80 1.0")", R"(name="workspace_upper" data="1.0 0.7 0.9")");
  const World k = Load(xml);
  ASSERT_TRUE(k.ok) << k.error;
  EXPECT_EQ(k.world.grill_x_range_m, Eigen::Vector2d(0.55, 0.95));
  EXPECT_EQ(k.world.grill_y_range_m, Eigen::Vector2d(-0.3, 0.1));
  EXPECT_EQ(k.world.site_upper_m, Eigen::Vector3d(1.0, 0.7, 0.9));
}

TEST(PlannerWorldTest, AGrillOutOfReachIsAnErrorNamingBoth) {
  // The grill moved to x in [1.3, 1.9]: nowhere within the arm's reach.
  const World k = Load(Replace(KitchenXml(), R"(pos="0.75 -0.15 0.036" size="0.30 0.50 0.036")",
                               R"(pos="1.6 -0.15 0.036" size="0.30 0.50 0.036")"));
  EXPECT_FALSE(k.ok);
  EXPECT_THAT(k.error, AllOf(HasSubstr("no burger can be planned for"), HasSubstr("x in [1.36, 1.84]"),
                             HasSubstr("grill_reach_x [0.55, 0.95]")));
}

TEST(PlannerWorldTest, AKitchenWithoutTheWorldsFactsNamesEachMissingNumeric) {
  std::string xml = Replace(KitchenXml(), R"(<numeric name="workspace_lower" data="0.15 -0.80 0.0"/>)", "");
  xml = Replace(xml, R"(<numeric name="grill_reach_x" data="0.55 0.95"/>)", R"(<numeric name="grill_reach_x" data="0.95 0.55"/>)");
  const World k = Load(xml);
  EXPECT_FALSE(k.ok);
  EXPECT_THAT(k.error, AllOf(HasSubstr("custom numeric 'workspace_lower' with 3 values"),
                             HasSubstr("custom numeric 'grill_reach_x' must be lower < upper")));
}

TEST(PlannerWorldTest, AnUnsetWorldPlansNothing) {
  planner::PlannerWorld unset;
  std::string error;
  EXPECT_FALSE(unset.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("grill_x_range_m = [nan, nan] m is unset"));
  EXPECT_FALSE(planner::ValidateBurgerLocation(unset, Eigen::Vector3d(0.75, 0, 0.072), &error));
  EXPECT_THAT(error, HasSubstr("planner world: grill_x_range_m"));
}

}  // namespace
}  // namespace spatula::trials
