#include "sim/model_loader.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/kitchen.h"
#include "test/test_models.h"

namespace spatula::sim {
namespace {

using ::testing::HasSubstr;

TEST(ModelLoaderTest, MissingFileIsNamed) {
  std::string error;
  EXPECT_EQ(LoadModelFromFile("no/such/world.xml", &error), nullptr);
  EXPECT_THAT(error, HasSubstr("no/such/world.xml: no such file"));
}

TEST(ModelLoaderTest, ParseErrorNamesFileAndLine) {
  const std::string path = ::testing::TempDir() + "broken_world.xml";
  std::ofstream(path) << "<mujoco>\n  <worldbody>\n    <geom type=\"sphere\" size=\"0.1\">\n"
                         "</mujoco>\n";
  std::string error;
  EXPECT_EQ(LoadModelFromFile(path, &error), nullptr);
  EXPECT_THAT(error, HasSubstr(path));
  EXPECT_THAT(error, HasSubstr("Line number=3"));
}

TEST(ModelLoaderTest, WorldWithoutTheKitchenNamesListsEveryMissingPart) {
  std::string error;
  ModelPtr model = LoadModelFromString(test::kTestArmXml, &error);
  ASSERT_NE(model, nullptr) << error;
  KitchenLayout layout;
  EXPECT_FALSE(ResolveKitchenLayout(model.get(), "test_arm.xml", &layout, &error));
  EXPECT_THAT(error, HasSubstr("test_arm.xml is not a spatula kitchen world"));
  EXPECT_THAT(error, HasSubstr("joint 'joint1'"));
  EXPECT_THAT(error, HasSubstr("site 'spatula_site'"));
  EXPECT_THAT(error, HasSubstr("camera 'overhead'"));
  EXPECT_THAT(error, HasSubstr("geom 'grill'"));
}

TEST(ModelLoaderTest, RelativePathsResolveAgainstTheRepository) {
  EXPECT_NE(ResolveRepoPath(kDefaultModelPath), kDefaultModelPath);
}

}  // namespace
}  // namespace spatula::sim
