#include "backend/odometry_calibration.h"

#include <random>

#include <gtest/gtest.h>

#include "backend/fusion.h"

namespace contextslam::backend {
namespace {

// A straight drive in 0.5 m keyframe steps, filter and odometry both from the truth; the
// odometry's steps get Gaussian noise of 'sigma_m' in x and y.
struct Drive {
  std::vector<frontend::SensorFrame> frames;
  std::vector<frontend::StampedPose> filter;
  std::vector<std::size_t> keyframes;
};

Drive MakeDrive(std::size_t steps, double sigma_m, unsigned seed) {
  Drive drive;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  frontend::Pose2 odometry;
  for (std::size_t i = 0; i <= steps; ++i) {
    const frontend::Pose2 truth(0.5 * static_cast<double>(i), 0.0, 0.0);
    if (i > 0) odometry = odometry.Compose(frontend::Pose2(0.5 + noise(rng), noise(rng), 0.0));
    frontend::SensorFrame frame;
    frame.timestamp_s = static_cast<double>(i);
    frame.odometry.pose = odometry;
    drive.frames.push_back(frame);
    drive.filter.push_back({frame.timestamp_s, truth});
    drive.keyframes.push_back(i);
  }
  return drive;
}

TEST(OdometryCalibrationTest, ScaleIsTheOdometryNoiseOverTheModel) {
  RelativeEdgeNoise model;  // σ = 0.01 + 0.02 · 0.5 = 0.02 m per 0.5 m step
  model.sigma_xy_m = 0.01;
  model.sigma_xy_per_m = 0.02;
  for (const double factor : {0.3, 1.0, 2.5}) {
    const Drive drive = MakeDrive(4000, factor * 0.02, 7);
    // The median of 4,000 χ² draws is within a few per cent of its value (its standard error
    // is about 1.6 %); the step lengths' noise changes σ by under 1 %.
    EXPECT_NEAR(OdometryTranslationNoiseScale(drive.frames, drive.filter, drive.keyframes, model), factor,
                0.06 * factor)
        << factor;
  }
}

TEST(OdometryCalibrationTest, TooFewPairsLeaveTheModelAsItIs) {
  RelativeEdgeNoise model;
  const Drive drive = MakeDrive(10, 0.1, 3);
  EXPECT_EQ(OdometryTranslationNoiseScale(drive.frames, drive.filter, drive.keyframes, model, 20), 1.0);
  EXPECT_NE(OdometryTranslationNoiseScale(drive.frames, drive.filter, drive.keyframes, model, 5), 1.0);
}

}  // namespace
}  // namespace contextslam::backend
