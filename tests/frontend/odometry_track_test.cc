#include "frontend/odometry_track.h"

#include <gtest/gtest.h>

namespace contextslam::frontend {
namespace {

Odometry Reading(double t, double x, double theta, double tv = 0.0) { return {t, Pose2(x, 0.0, theta), tv, 0.0}; }

TEST(OdometryTrackTest, InterpolatesHoldsAndHitsReadingsExactly) {
  // Given out of order: the track sorts by time.
  const OdometryTrack track({Reading(2.0, 1.0, 3.0, 0.7), Reading(1.0, 0.0, -3.0, 0.5)});
  const Odometry middle = track.At(1.25);
  EXPECT_EQ(middle.timestamp_s, 1.25);
  EXPECT_DOUBLE_EQ(middle.pose.x_m, 0.25);
  // From -3 to 3 rad along the shorter arc, through ±pi.
  EXPECT_NEAR(middle.pose.theta_rad, -3.0 - 0.25 * (2 * M_PI - 6.0), 1e-12);
  EXPECT_EQ(middle.tv_mps, 0.5);
  EXPECT_EQ(track.At(0.0).pose.x_m, 0.0);  // held before the first
  EXPECT_EQ(track.At(9.0).pose.x_m, 1.0);  // and after the last
  const Odometry exact = track.At(2.0);
  EXPECT_EQ(exact.pose.x_m, 1.0);
  EXPECT_EQ(exact.pose.theta_rad, Pose2(0, 0, 3.0).theta_rad);
  EXPECT_EQ(exact.tv_mps, 0.7);
}

}  // namespace
}  // namespace contextslam::frontend
