#include "trials/tray_spots.h"

#include <cmath>

#include <gtest/gtest.h>

namespace spatula::trials {
namespace {

// Positions are computed in a few flops; this is rounding.
constexpr double kTolM = 1e-12;

TEST(TraySpotsTest, SpotsLieOnTheArcThroughTheTrayCentreSpacedAlongIt) {
  const Eigen::Vector3d tray_W(0.50, 0.57, 0.06);
  const Eigen::Vector3d a = TraySpot(tray_W, 0), b = TraySpot(tray_W, 1);
  EXPECT_LT((a - tray_W).norm(), kTolM);  // the first is the tray's centre
  // Both at the tray's distance from the base and on its top.
  EXPECT_NEAR(b.head<2>().norm(), tray_W.head<2>().norm(), kTolM);
  EXPECT_NEAR(b.z(), tray_W.z(), kTolM);
  // 15 cm apart along the arc, the second turned toward +y about the base.
  const double r = tray_W.head<2>().norm();
  const double arc = r * (std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()));
  EXPECT_NEAR(arc, kTraySpotSpacingM, 1e-9);
  EXPECT_GT(b.y(), a.y());
}

TEST(TraySpotsTest, AFreeSpotOtherThanTheTakenOneElseTheOneFreeSoonest) {
  TraySpots spots;
  EXPECT_EQ(spots.FreeSpot(0), 0);
  EXPECT_EQ(spots.FreeSpot(0, /*taken=*/0), 1);
  spots.TakeUntil(0, 20);
  EXPECT_FALSE(spots.FreeBy(0, 19));
  EXPECT_TRUE(spots.FreeBy(0, 20));
  EXPECT_EQ(spots.FreeSpot(10), 1);
  spots.TakeUntil(1, 15);
  EXPECT_EQ(spots.FreeSpot(10), 1);  // neither free: spot 1 is free sooner
  EXPECT_EQ(spots.FreeSpot(25), 0);  // both free: the first
}

TEST(TraySpotsTest, APattyLiesOnTheTrayOnlyOnItsTopFace) {
  sim::TrayTop tray;
  tray.centre_xy_W = Eigen::Vector2d(0.5, 0.57);
  tray.half_size_m = Eigen::Vector2d(0.12, 0.12);
  tray.top_z_m = 0.06;
  EXPECT_TRUE(LiesOnTray(Eigen::Vector3d(0.55, 0.60, 0.07), tray));
  EXPECT_FALSE(LiesOnTray(Eigen::Vector3d(0.55, 0.60, 0.04), tray));  // fell below it
  EXPECT_FALSE(LiesOnTray(Eigen::Vector3d(0.80, 0.60, 0.07), tray));  // beside it
}

}  // namespace
}  // namespace spatula::trials
