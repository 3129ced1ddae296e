#include "trials/realism.h"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace spatula::trials {
namespace {

using ::testing::HasSubstr;

TEST(RealismTest, TheIdealProfileDrawsThePerfectWorld) {
  const RealismDraw d = DrawRealism(IdealProfile(), 42);
  EXPECT_TRUE(d.world.camera_offset_m.isZero());
  EXPECT_TRUE(d.world.camera_rotation_rad.isZero());
  EXPECT_EQ(d.camera.exposure_gain, 1.0);
  EXPECT_EQ(d.camera.noise_grey, 0.0);
  EXPECT_EQ(d.sensing.encoder_noise_rad, 0.0);
  EXPECT_FALSE(d.sensing.velocity_from_encoder);
  EXPECT_EQ(d.sensing.control_delay_steps, 0);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(d.world.link_mass_scale[j], 1.0);
    EXPECT_TRUE(d.world.link_com_offset_m[j].isZero());
    EXPECT_EQ(d.world.joint_coulomb_nm[j], 0.0);
  }
  EXPECT_TRUE(std::isnan(d.world.burger_thickness_m));
  // The scene as the model draws it.
  std::string error;
  EXPECT_TRUE(d.world.look.IsValid(&error)) << error;
  EXPECT_TRUE(std::isnan(d.world.look.light_scale));
  EXPECT_TRUE(std::isnan(d.world.look.light_temperature_k));
  EXPECT_TRUE(d.world.look.light_dir_W.isZero());
  EXPECT_TRUE(std::isnan(d.world.look.raw_shade));
  EXPECT_TRUE(std::isnan(d.world.look.seared_shade));
}

TEST(RealismTest, PaperDrawsStayInTheirRangesAndAreFixedByTheSeed) {
  const RealismProfile p = PaperProfile();
  std::string error;
  ASSERT_TRUE(p.IsValid(&error)) << error;
  double max_camera_offset = 0;
  int delays[3] = {0, 0, 0};
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    const RealismDraw d = DrawRealism(p, seed);
    ASSERT_TRUE(d.world.IsValid(&error)) << error;
    ASSERT_TRUE(d.sensing.IsValid(&error)) << error;
    ASSERT_TRUE(d.camera.IsValid(&error)) << error;
    max_camera_offset = std::max(max_camera_offset, d.world.camera_offset_m.cwiseAbs().maxCoeff());
    EXPECT_GE(d.camera.exposure_gain, 0.85);
    EXPECT_LE(d.camera.exposure_gain, 1.15);
    ASSERT_GE(d.sensing.control_delay_steps, 1);
    ASSERT_LE(d.sensing.control_delay_steps, 2);
    ++delays[d.sensing.control_delay_steps];
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_NEAR(d.world.link_mass_scale[j], 1.0, 0.10 + 1e-12);
      EXPECT_LE(d.world.link_com_offset_m[j].cwiseAbs().maxCoeff(), 0.005);
      EXPECT_GE(d.world.joint_coulomb_nm[j], 0.5 * p.joint_coulomb_nm[j] - 1e-12);
      EXPECT_LE(d.world.joint_coulomb_nm[j], 1.5 * p.joint_coulomb_nm[j] + 1e-12);
    }
    EXPECT_GE(d.world.burger_thickness_m, 0.012);
    EXPECT_LE(d.world.burger_thickness_m, 0.018);
  }
  // 200 normal draws of sigma 2 mm: the largest is a few sigma, not zero.
  EXPECT_GT(max_camera_offset, 0.002);
  EXPECT_LT(max_camera_offset, 0.012);
  EXPECT_GT(delays[1], 50);
  EXPECT_GT(delays[2], 50);
  // The same seed, the same world; another seed, another.
  const RealismDraw a = DrawRealism(p, 7), b = DrawRealism(p, 7), c = DrawRealism(p, 8);
  EXPECT_EQ(RealismToJson(p, a), RealismToJson(p, b));
  EXPECT_NE(RealismToJson(p, a), RealismToJson(p, c));
}

TEST(RealismTest, TheRecordNamesTheProfileAndEveryDraw) {
  const nlohmann::json j = RealismToJson(PaperProfile(), DrawRealism(PaperProfile(), 3));
  EXPECT_EQ(j["profile"], "paper");
  for (const char* key : {"camera_offset_m", "camera_rotation_rad", "exposure_gain", "pixel_noise_grey",
                          "encoder_noise_rad", "control_delay_steps", "link_mass_scale", "link_com_offset_m",
                          "joint_viscous_nm_s_per_rad", "joint_coulomb_nm", "burger_thickness_m"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["link_mass_scale"].size(), 6u);
}

TEST(RealismTest, IndustrialDrawsSpanTheOrdinaryCell) {
  const RealismProfile p = IndustrialProfile();
  std::string error;
  ASSERT_TRUE(p.IsValid(&error)) << error;
  int delays[kMaxControlDelaySteps + 1] = {};
  double thinnest = 1, thickest = 0, lightest = 2, heaviest = 0, max_friction_scale = 0;
  for (uint64_t seed = 1; seed <= 400; ++seed) {
    const RealismDraw d = DrawRealism(p, seed);
    ASSERT_TRUE(d.world.IsValid(&error)) << error;
    ASSERT_GE(d.sensing.control_delay_steps, 2);
    ASSERT_LE(d.sensing.control_delay_steps, 8);
    ++delays[d.sensing.control_delay_steps];
    EXPECT_GE(d.camera.exposure_gain, 0.6);
    EXPECT_LE(d.camera.exposure_gain, 1.4);
    thinnest = std::min(thinnest, d.world.burger_thickness_m);
    thickest = std::max(thickest, d.world.burger_thickness_m);
    for (int j = 0; j < kNumJoints; ++j) {
      lightest = std::min(lightest, d.world.link_mass_scale[j]);
      heaviest = std::max(heaviest, d.world.link_mass_scale[j]);
      EXPECT_LE(d.world.link_com_offset_m[j].cwiseAbs().maxCoeff(), 0.010);
      max_friction_scale = std::max(max_friction_scale, d.world.joint_coulomb_nm[j] / p.joint_coulomb_nm[j]);
    }
  }
  // Every delay of 2-8 ms is drawn (400 draws of 7 equal chances: each
  // about 57 times), and the draws reach near the ends of each range.
  for (int steps = 2; steps <= 8; ++steps) EXPECT_GT(delays[steps], 25) << steps << " ms";
  EXPECT_LT(thinnest, 0.0105);
  EXPECT_GT(thickest, 0.0215);
  EXPECT_LT(lightest, 0.82);
  EXPECT_GT(heaviest, 1.18);
  EXPECT_GT(max_friction_scale, 2.3);
  EXPECT_LE(max_friction_scale, 2.5 + 1e-12);
}

// The light and colour draws span their ranges, each independent of the
// others, and a tilt keeps the light pointing down.
TEST(RealismTest, IndustrialLightAndColourDrawsSpanTheirRanges) {
  const RealismProfile p = IndustrialProfile();
  double lo_scale = 9, hi_scale = 0, lo_k = 1e9, hi_k = 0, max_tilt = 0, lo_raw = 1, hi_raw = 0, lo_sear = 1, hi_sear = 0;
  for (uint64_t seed = 1; seed <= 400; ++seed) {
    const sim::SceneLook l = DrawRealism(p, seed).world.look;
    std::string error;
    ASSERT_TRUE(l.IsValid(&error)) << error;
    lo_scale = std::min(lo_scale, l.light_scale);
    hi_scale = std::max(hi_scale, l.light_scale);
    lo_k = std::min(lo_k, l.light_temperature_k);
    hi_k = std::max(hi_k, l.light_temperature_k);
    ASSERT_LT(l.light_dir_W.z(), 0);
    max_tilt = std::max(max_tilt, std::acos(-l.light_dir_W.z()));
    lo_raw = std::min(lo_raw, l.raw_shade);
    hi_raw = std::max(hi_raw, l.raw_shade);
    lo_sear = std::min(lo_sear, l.seared_shade);
    hi_sear = std::max(hi_sear, l.seared_shade);
  }
  // 400 uniform draws come within about 1 % of each end.
  EXPECT_GE(lo_scale, 0.7);
  EXPECT_LT(lo_scale, 0.72);
  EXPECT_LE(hi_scale, 1.3);
  EXPECT_GT(hi_scale, 1.28);
  EXPECT_GE(lo_k, 2700);
  EXPECT_LT(lo_k, 2800);
  EXPECT_LE(hi_k, 6500);
  EXPECT_GT(hi_k, 6400);
  EXPECT_LE(max_tilt, 0.6 + 1e-9);
  EXPECT_GT(max_tilt, 0.58);
  EXPECT_LT(lo_raw, 0.02);
  EXPECT_GT(hi_raw, 0.98);
  EXPECT_LT(lo_sear, 0.02);
  EXPECT_GT(hi_sear, 0.98);
  // Recorded with the trial.
  const nlohmann::json j = RealismToJson(p, DrawRealism(p, 3));
  for (const char* key : {"light_scale", "light_temperature_k", "light_dir_W", "raw_shade", "seared_shade"}) {
    EXPECT_TRUE(j.contains(key) && j[key].is_number() != j[key].is_array()) << key;
  }
}

TEST(RealismTest, ALightRangeOutsideItsQuantityIsRejected) {
  RealismProfile p = IndustrialProfile();
  p.light_temperature_lo_k = 900;
  std::string error;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("realism.light_temperature_k[0] = 900 must be in [1500, 10000]"));
  p = IndustrialProfile();
  p.raw_shade_hi = 1.5;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("realism.raw_shade[1] = 1.5 must be in [0, 1]"));
}

TEST(RealismTest, EveryNamedProfileIsFoundAndValid) {
  for (const std::string& name : RealismProfileNames()) {
    RealismProfile p;
    ASSERT_TRUE(ProfileByName(name, &p)) << name;
    EXPECT_EQ(p.name, name);
    std::string error;
    EXPECT_TRUE(p.IsValid(&error)) << name << ": " << error;
  }
  EXPECT_EQ(RealismProfileNameList(), "paper, ideal, industrial");
}

TEST(RealismTest, ProfilesAreFoundByNameAndBadOnesRejected) {
  RealismProfile p;
  EXPECT_TRUE(ProfileByName("paper", &p));
  EXPECT_EQ(p.name, "paper");
  EXPECT_FALSE(ProfileByName("perfect", &p));
  p = PaperProfile();
  p.link_mass_variation = 0.9;
  std::string error;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("realism.link_mass_variation = 0.9 must be in [0, 0.3]"));
}

}  // namespace
}  // namespace spatula::trials
