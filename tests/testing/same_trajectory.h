#pragma once

#include <vector>

#include <gtest/gtest.h>

#include "frontend/trajectory_io.h"

namespace contextslam::testing {

// Asserts that two trajectories are the same bit for bit: stamps and poses.
inline void ExpectSameTrajectory(const std::vector<frontend::StampedPose>& a,
                                 const std::vector<frontend::StampedPose>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].timestamp_s, b[i].timestamp_s) << "frame " << i;
    ASSERT_EQ(a[i].pose.x_m, b[i].pose.x_m) << "frame " << i;
    ASSERT_EQ(a[i].pose.y_m, b[i].pose.y_m) << "frame " << i;
    ASSERT_EQ(a[i].pose.theta_rad, b[i].pose.theta_rad) << "frame " << i;
  }
}

}  // namespace contextslam::testing
