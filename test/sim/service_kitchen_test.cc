#include "sim/service_kitchen.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/model_loader.h"
#include "test/test_models.h"

namespace spatula::sim {
namespace {

std::string KitchenXml() {
  std::ifstream in(test::KitchenModelPath());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ServiceKitchenTest, FivePattiesParkedOutOfTheWay) {
  std::string error;
  const std::string xml = KitchenXmlWithBurgers(KitchenXml(), 5, &error);
  ASSERT_FALSE(xml.empty()) << error;
  ModelPtr model = LoadModelFromString(xml, &error, std::filesystem::path(test::KitchenModelPath()).parent_path().string());
  ASSERT_TRUE(model) << error;
  KitchenLayout layout;
  ASSERT_TRUE(ResolveKitchenLayout(model.get(), "kitchen", &layout, &error)) << error;
  std::vector<ServiceBurgerIds> ids;
  ASSERT_TRUE(FindServiceBurgers(model.get(), 5, &ids, &error)) << error;
  ASSERT_EQ(ids.size(), 5u);
  EXPECT_EQ(ids[0].body_id, layout.burger_body_id);
  // Every copy has the patty's geoms (core, 16 rim capsules, 2 marks).
  for (const ServiceBurgerIds& id : ids) EXPECT_EQ(model->body_geomnum[id.body_id], 19);
  // At home every patty rests on the counter at its parking spot, still
  // there after a second of simulation (nothing touches it).
  DataPtr data = MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), layout.home_key_id);
  for (int i = 0; i < 1000; ++i) mj_step(model.get(), data.get());
  for (size_t k = 0; k < ids.size(); ++k) {
    const Eigen::Vector3d p(data->xpos + 3 * ids[k].body_id);
    EXPECT_NEAR((p.head<2>() - ParkingSpot(k).head<2>()).norm(), 0, 1e-3) << k;
    EXPECT_NEAR(p.z(), 0.0075, 1e-3) << k;
  }
  // A layout for patty 3 watches patty 3.
  EXPECT_EQ(LayoutForBurger(layout, ids[2]).burger_joint_id, ids[2].joint_id);
}

TEST(ServiceKitchenTest, BadCountsAndModelsAreRefused) {
  std::string error;
  EXPECT_TRUE(KitchenXmlWithBurgers(KitchenXml(), 0, &error).empty());
  EXPECT_THAT(error, ::testing::HasSubstr("1 to 12"));
  EXPECT_TRUE(KitchenXmlWithBurgers(KitchenXml(), kMaxServiceBurgers + 1, &error).empty());
  EXPECT_TRUE(KitchenXmlWithBurgers("<mujoco/>", 2, &error).empty());
  EXPECT_THAT(error, ::testing::HasSubstr("exactly one body named 'burger'"));
}

}  // namespace
}  // namespace spatula::sim
