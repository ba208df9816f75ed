#include "backend/fusion.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

// Five frames along x, keyframes at 0, 2 and 4.
std::vector<frontend::StampedPose> Filter() {
  std::vector<frontend::StampedPose> t;
  for (int i = 0; i < 5; ++i) t.push_back({1.0 * i, frontend::Pose2(0.5 * i, 0.0, 0.0)});
  return t;
}

TEST(InterpolateFromKeyframesTest, UnmovedKeyframesGiveTheFilterTrajectoryBack) {
  const auto filter = Filter();
  const std::vector<Se2Vertex> keyframes = {{0, 0.0, 0.0, 0.0}, {1, 1.0, 0.0, 0.0}, {2, 2.0, 0.0, 0.0}};
  const auto t = InterpolateFromKeyframes(filter, {0, 2, 4}, keyframes);
  ASSERT_EQ(t.size(), filter.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].timestamp_s, filter[i].timestamp_s);
    EXPECT_NEAR(t[i].pose.x_m, filter[i].pose.x_m, 1e-12);
    EXPECT_NEAR(t[i].pose.y_m, 0.0, 1e-12);
  }
}

TEST(InterpolateFromKeyframesTest, FramesBetweenKeyframesBlendTheTwoCorrections) {
  const auto filter = Filter();
  // Keyframe 1 moved up by 0.2 m, keyframe 2 by 0.4 m; frame 1 is halfway between 0 and 1,
  // frame 3 halfway between 1 and 2.
  const std::vector<Se2Vertex> keyframes = {{0, 0.0, 0.0, 0.0}, {1, 1.0, 0.2, 0.0}, {2, 2.0, 0.4, 0.0}};
  const auto t = InterpolateFromKeyframes(filter, {0, 2, 4}, keyframes);
  EXPECT_NEAR(t[1].pose.y_m, 0.1, 1e-12);
  EXPECT_NEAR(t[2].pose.y_m, 0.2, 1e-12);
  EXPECT_NEAR(t[3].pose.y_m, 0.3, 1e-12);
  EXPECT_NEAR(t[4].pose.y_m, 0.4, 1e-12);
  EXPECT_NEAR(t[3].pose.x_m, 1.5, 1e-12);
}

TEST(FuseFilterResultTest, ATrajectoryOfTheWrongLengthIsAnError) {
  const std::vector<frontend::SensorFrame> frames(3);
  const auto fused =
      FuseFilterResult(frames, Filter(), mapping::ScanMatcher{mapping::ScanMatcherOptions{}}, {}, {}, {});
  ASSERT_FALSE(fused.ok());
  EXPECT_NE(fused.error().ToString().find("one pose per frame"), std::string::npos);
}

// A straight run of 'count' frames 0.1 m apart whose odometry is exact and whose filter poses
// are shrunk by 'filter_scale' (as a filter drifting along a corridor would give them).
struct StraightRun {
  std::vector<frontend::SensorFrame> frames;
  std::vector<frontend::StampedPose> filter;
};
StraightRun MakeStraightRun(int count, double filter_scale) {
  StraightRun run;
  for (int i = 0; i < count; ++i) {
    frontend::SensorFrame frame;
    frame.timestamp_s = i;
    frame.odometry = {frame.timestamp_s, frontend::Pose2(0.1 * i, 0.0, 0.0)};
    run.frames.push_back(frame);
    run.filter.push_back({frame.timestamp_s, frontend::Pose2(0.1 * i * filter_scale, 0.0, 0.0)});
  }
  return run;
}

FusionOptions WithoutClosures() {
  FusionOptions options;
  options.scan_closures.enabled = false;
  options.context_closures = false;
  return options;
}

TEST(FuseFilterResultTest, WithoutOdometryEdgesTheGraphKeepsTheFiltersMotion) {
  const StraightRun run = MakeStraightRun(101, 0.97);
  FusionOptions options = WithoutClosures();
  options.odometry_edges = false;
  const auto fused =
      FuseFilterResult(run.frames, run.filter, mapping::ScanMatcher{mapping::ScanMatcherOptions{}}, {}, {}, options);
  ASSERT_TRUE(fused.ok()) << fused.error().ToString();
  EXPECT_NEAR(fused.value().trajectory.back().pose.x_m, 9.7, 1e-6);
}

TEST(FuseFilterResultTest, OdometryEdgesPullAShrunkRunTowardsTheOdometryByTheirInformation) {
  const StraightRun run = MakeStraightRun(101, 0.97);
  const FusionOptions options = WithoutClosures();
  const auto fused =
      FuseFilterResult(run.frames, run.filter, mapping::ScanMatcher{mapping::ScanMatcherOptions{}}, {}, {}, options);
  ASSERT_TRUE(fused.ok()) << fused.error().ToString();
  const FusionResult& result = fused.value();
  // Two edges between each pair of consecutive keyframes: the filter's and the odometry's.
  ASSERT_GE(result.keyframe_frames.size(), 3u);
  EXPECT_EQ(result.graph.pose_edges.size(), 2 * (result.keyframe_frames.size() - 1));
  // Along a chain each step is the information-weighted mean of the two measured steps.
  double expected_end = 0.0;
  for (std::size_t k = 1; k < result.keyframe_frames.size(); ++k) {
    const double odometry_step = 0.1 * static_cast<double>(result.keyframe_frames[k] - result.keyframe_frames[k - 1]);
    const double filter_step = 0.97 * odometry_step;
    const double filter_sigma = options.relative.sigma_xy_m + options.relative.sigma_xy_per_m * filter_step;
    const double odometry_sigma = options.odometry.sigma_xy_m + options.odometry.sigma_xy_per_m * odometry_step;
    const double wf = 1.0 / (filter_sigma * filter_sigma), wo = 1.0 / (odometry_sigma * odometry_sigma);
    expected_end += (wf * filter_step + wo * odometry_step) / (wf + wo);
  }
  const double end = result.graph.poses.back().x_m;
  EXPECT_NEAR(end, expected_end, 1e-4);
  // Between the two, and a real part of the way to the odometry's 10 m.
  EXPECT_GT(end, 9.7 + 0.25 * 0.3);
  EXPECT_LT(end, 10.0);
}

// A laser 1° per beam between the walls y = ±1 of a corridor along x (no return beyond 10 m).
frontend::LaserScan CorridorScan() {
  frontend::LaserScan scan;
  scan.angle_min_rad = -3.0;
  scan.angle_increment_rad = 3.14159265358979323846 / 180.0;
  scan.range_max_m = 10.0;
  for (int i = 0; i < 344; ++i) {
    const double s = std::abs(std::sin(scan.BeamAngle(i)));
    scan.ranges_m.push_back(static_cast<float>(s > 0.1 ? std::min(1.0 / s, 10.0) : 10.0));
  }
  return scan;
}

TEST(FuseFilterResultTest, AlongACorridorTheOdometryHoldsMoreOfTheMotion) {
  StraightRun run = MakeStraightRun(101, 0.97);
  for (frontend::SensorFrame& frame : run.frames) frame.scan = CorridorScan();
  auto end_with_floor = [&](double floor) {
    FusionOptions options = WithoutClosures();
    options.degenerate_match_floor = floor;
    const auto fused =
        FuseFilterResult(run.frames, run.filter, mapping::ScanMatcher{mapping::ScanMatcherOptions{}}, {}, {}, options);
    EXPECT_TRUE(fused.ok()) << fused.error().ToString();
    return fused.ok() ? fused.value().graph.poses.back().x_m : 0.0;
  };
  const double whole = end_with_floor(1.0), reduced = end_with_floor(0.3);
  // The filter's steps weigh 0.3 of what they did along x, so the chain moves toward the
  // odometry's 10 m; across the corridor nothing changes.
  EXPECT_GT(reduced, whole + 0.02);
  EXPECT_LT(reduced, 10.0);
}

}  // namespace
}  // namespace contextslam::backend
