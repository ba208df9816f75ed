// Reads the ROS 1 bags of ../shared/data/bags/ and checks that they give the frames of the CARMEN
// logs made from them (../shared/data/carmen/): the same scans, stamps and odometry. Skips when
// the folder is absent.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "frontend/carmen_log_reader.h"
#include "frontend/ros_bag_reader.h"
#include "frontend/sensor_frames.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::frontend {
namespace {

std::string SharedFile(const std::string& name) {
  const std::string dir = testing::SharedDataDir();
  return dir.empty() ? "" : dir + "/" + name;
}

#define SKIP_WITHOUT(path) \
  if ((path).empty()) GTEST_SKIP() << "../shared/data is absent: real-bag test skipped"

struct FrameDifferences {
  double max_pose = 0.0;       // metres or radians
  double max_angle_min = 0.0;  // radians
  double max_fov = 0.0;        // radians, beam 0 to beam N-1
  std::size_t range_mismatches = 0, no_return_mismatches = 0, stamp_mismatches = 0, pose_mismatches = 0;
};

FrameDifferences Compare(const std::vector<SensorFrame>& bag, const std::vector<SensorFrame>& carmen) {
  FrameDifferences d;
  for (std::size_t i = 0; i < bag.size(); ++i) {
    const SensorFrame& a = bag[i];
    const SensorFrame& b = carmen[i];
    d.stamp_mismatches += a.timestamp_s != b.timestamp_s;
    d.max_pose = std::max({d.max_pose, std::abs(a.odometry.pose.x_m - b.odometry.pose.x_m),
                           std::abs(a.odometry.pose.y_m - b.odometry.pose.y_m),
                           std::abs(NormalizeAngle(a.odometry.pose.theta_rad - b.odometry.pose.theta_rad))});
    d.pose_mismatches += std::abs(a.odometry.pose.x_m - b.odometry.pose.x_m) > 1e-6 ||
                         std::abs(a.odometry.pose.y_m - b.odometry.pose.y_m) > 1e-6 ||
                         std::abs(NormalizeAngle(a.odometry.pose.theta_rad - b.odometry.pose.theta_rad)) > 1e-6;
    d.max_angle_min = std::max(d.max_angle_min, std::abs(a.scan.angle_min_rad - b.scan.angle_min_rad));
    const double n = static_cast<double>(a.scan.size() - 1);
    d.max_fov = std::max(d.max_fov, std::abs(n * (a.scan.angle_increment_rad - b.scan.angle_increment_rad)));
    if (a.scan.ranges_m != b.scan.ranges_m) ++d.range_mismatches;
    for (std::size_t k = 0; k < a.scan.size(); ++k)
      d.no_return_mismatches += a.scan.IsNoReturn(k) != b.scan.IsNoReturn(k);
  }
  return d;
}

// 'overlap_frames': the scans whose odometry differs because the log holds stretches recorded
// twice over with overlapping stamps: a CARMEN line carries the pose interpolated among its
// neighbours in the file, a bag only stamps, so the reader interpolates in time order.
void ExpectSameFrames(const std::string& bag_name, const std::string& carmen_name, double fov_difference_rad,
                      std::size_t overlap_frames) {
  const std::string bag_path = SharedFile("bags/" + bag_name);
  SKIP_WITHOUT(bag_path);
  auto bag = ReadRosBag(bag_path, {}, {});
  ASSERT_TRUE(bag.ok()) << bag.error().ToString();
  auto carmen = ReadCarmenLog(SharedFile("carmen/" + carmen_name), {});
  ASSERT_TRUE(carmen.ok()) << carmen.error().ToString();
  const auto bag_frames = BuildSensorFrames(bag.value());
  const auto carmen_frames = BuildSensorFrames(carmen.value());
  ASSERT_EQ(bag_frames.size(), carmen_frames.size());
  const FrameDifferences d = Compare(bag_frames, carmen_frames);
  EXPECT_EQ(d.stamp_mismatches, 0u);
  EXPECT_EQ(d.range_mismatches, 0u);
  EXPECT_EQ(d.no_return_mismatches, 0u);
  EXPECT_EQ(d.pose_mismatches, overlap_frames);
  if (overlap_frames == 0) {
    EXPECT_LE(d.max_pose, 5.1e-7);  // the CARMEN logs round poses to 1e-6
  }
  // Both start at -90°; the bags spread the beams over exactly 180°, FLASER over 180° - 180°/N.
  EXPECT_LE(d.max_angle_min, 1e-7);
  EXPECT_NEAR(d.max_fov, fov_difference_rad, 1e-6);
  EXPECT_EQ(bag.value().report.message_counts.at("ODOM"), carmen.value().report.message_counts.at("ODOM"));
}

TEST(RealRosBagsTest, IntelBagGivesTheCarmenLogsFrames) {
  ExpectSameFrames("intel.orig.bag", "intel.clf.gz", M_PI / 180.0, 594);
}

TEST(RealRosBagsTest, Fr079BagGivesTheCarmenLogsFrames) {
  ExpectSameFrames("fr079.orig.bag", "fr079.clf.gz", M_PI / 360.0, 0);
}

}  // namespace
}  // namespace contextslam::frontend
