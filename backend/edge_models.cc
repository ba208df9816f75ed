#include "backend/edge_models.h"

#include <cmath>

#include <Eigen/Geometry>

namespace contextslam::backend {

Eigen::Matrix3d RelativeInformation(const frontend::Pose2& motion, const RelativeEdgeNoise& noise) {
  const double distance = std::hypot(motion.x_m, motion.y_m);
  const double sigma_xy = noise.sigma_xy_m + noise.sigma_xy_per_m * distance;
  const double sigma_yaw =
      noise.sigma_yaw_rad + noise.sigma_yaw_per_m * distance + noise.sigma_yaw_per_rad * std::abs(motion.theta_rad);
  return Eigen::Vector3d(1.0 / (sigma_xy * sigma_xy), 1.0 / (sigma_xy * sigma_xy), 1.0 / (sigma_yaw * sigma_yaw))
      .asDiagonal();
}

Eigen::Matrix2d DetectionCovariance(const mapping::RangeBearing& rb, const mapping::ContextSensorNoise& noise,
                                    double floor_m) {
  const double c = std::cos(rb(1)), s = std::sin(rb(1));
  Eigen::Matrix2d j;
  j << c, -rb(0) * s, s, rb(0) * c;
  return j * noise.Covariance() * j.transpose() + floor_m * floor_m * Eigen::Matrix2d::Identity();
}

KeyframeDetection DetectionInKeyframe(const Eigen::Vector3d& position_in_robot, const frontend::Pose2& offset,
                                      const mapping::ContextSensorNoise& noise, double floor_m) {
  const mapping::RangeBearing rb = mapping::ToRangeBearing(position_in_robot);
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(offset.theta_rad).toRotationMatrix();
  KeyframeDetection d;
  d.point = offset.TransformPoint({rb(0) * std::cos(rb(1)), rb(0) * std::sin(rb(1))});
  d.covariance = r * DetectionCovariance(rb, noise, floor_m) * r.transpose();
  return d;
}

frontend::Pose2 PoseAtTime(const std::vector<frontend::StampedPose>& trajectory, std::size_t frame, double t) {
  const frontend::StampedPose& after = trajectory[frame];
  if (frame == 0 || t >= after.timestamp_s) return after.pose;
  const frontend::StampedPose& before = trajectory[frame - 1];
  const double span = after.timestamp_s - before.timestamp_s;
  if (span <= 0.0 || t <= before.timestamp_s) return before.pose;
  return frontend::Interpolate(before.pose, after.pose, (t - before.timestamp_s) / span);
}

std::string RelativeEdgeNoise::Validate() const {
  if (!(sigma_xy_m > 0.0)) return "sigma_xy_m must be positive";
  if (!(sigma_yaw_rad > 0.0)) return "sigma_yaw_rad must be positive";
  if (!(sigma_xy_per_m >= 0.0)) return "sigma_xy_per_m must not be negative";
  if (!(sigma_yaw_per_rad >= 0.0)) return "sigma_yaw_per_rad must not be negative";
  if (!(sigma_yaw_per_m >= 0.0)) return "sigma_yaw_per_m must not be negative";
  return "";
}

}  // namespace contextslam::backend
