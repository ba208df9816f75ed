#pragma once

#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "eval/wall_bitmap.h"
#include "eval/world.h"
#include "frontend/laser_scan.h"
#include "frontend/pose2.h"

namespace contextslam::eval {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

// What TrueRanges reports for a beam that hit no leg.
constexpr int kNoLeg = -1;

// Ranges are reported in whole millimetres, as real lidars do (and so logs stay small).
constexpr double kRangeResolutionM = 0.001;

// A circular obstacle in the world frame (a person's leg), metres.
struct Circle {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

// Exact distance in metres from 'origin_m' along the ray at world angle 'angle_rad' to the
// boundary of the first wall cell it enters (a grid traversal that visits every cell the ray
// crosses, Amanatides & Woo 1987), or kNoHit when no wall lies within 'max_range_m'. A ray that
// starts inside a wall returns 0.
double CastRayOnWalls(const WallBitmap& walls, const Eigen::Vector2d& origin_m, double angle_rad, double max_range_m);

// Distance along the ray from 'origin_m' with unit direction 'direction' to the first point of
// 'circle', or kNoHit when it misses or the origin is inside the circle.
double CastRayOnCircle(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& direction, const Circle& circle);

// A planar lidar in a simulated world (sensors.lidar): beams evenly spread over the field of
// view centred on the heading, ranges from exact ray casting on walls and legs, plus Gaussian
// noise, rounded to kRangeResolutionM. A beam that hits nothing within max_range reports
// max_range + 1 (a no-return).
class LidarSimulator {
 public:
  explicit LidarSimulator(const LidarSettings& settings);

  double AngleMin() const { return angle_min_rad_; }
  double AngleIncrement() const { return angle_increment_rad_; }
  double NoReturnRange() const { return settings_.max_range_m + 1.0; }
  const LidarSettings& settings() const { return settings_; }

  // The noise-free distances of every beam for a laser at 'laser_pose' (world frame), kNoHit
  // where nothing is within max range. 'legs' are extra circular obstacles. When 'hit_legs' is
  // given, it gets per beam the index into 'legs' of the leg the beam ended on, kNoLeg for a
  // wall or a no-return (the ground truth a leg detector is trained and scored on).
  void TrueRanges(const WallBitmap& walls, const std::vector<Circle>& legs, const frontend::Pose2& laser_pose,
                  std::vector<double>* ranges_m, std::vector<int>* hit_legs = nullptr) const;

  // One noisy scan (laser frame) taken at 'laser_pose' at 'timestamp_s'; 'hit_legs' as in
  // TrueRanges. Asking for it draws no extra noise: the scan is the same either way.
  frontend::LaserScan Scan(const WallBitmap& walls, const std::vector<Circle>& legs, const frontend::Pose2& laser_pose,
                           double timestamp_s, std::mt19937_64& rng, std::vector<int>* hit_legs = nullptr) const;

 private:
  LidarSettings settings_;
  double angle_min_rad_ = 0.0;
  double angle_increment_rad_ = 0.0;
};

}  // namespace contextslam::eval
