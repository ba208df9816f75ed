#pragma once

// How the backend turns measurements into edges: the information of a relative motion and the
// covariance of a text detection. Shared by the offline graph and the online one.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "frontend/pose2.h"
#include "frontend/trajectory_io.h"
#include "mapping/context_ekf.h"

namespace contextslam::backend {

// Noise of a relative-pose edge between consecutive keyframes: a floor plus parts that grow
// with the motion.
struct RelativeEdgeNoise {
  double sigma_xy_m = 0.01;
  double sigma_xy_per_m = 0.02;
  double sigma_yaw_rad = 0.003;
  double sigma_yaw_per_rad = 0.02;
  double sigma_yaw_per_m = 0.0;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// The wheel odometry's edge noise, before the calibration to the log scales its translational
// part (FusionOptions::calibrate_odometry).
inline RelativeEdgeNoise WheelOdometryNoise() {
  RelativeEdgeNoise noise;
  noise.sigma_xy_m = 0.005;
  noise.sigma_xy_per_m = 0.05;
  noise.sigma_yaw_rad = 0.02;
  noise.sigma_yaw_per_rad = 0.2;
  noise.sigma_yaw_per_m = 0.1;
  return noise;
}

// The diagonal information of 'motion' under 'noise'.
Eigen::Matrix3d RelativeInformation(const frontend::Pose2& motion, const RelativeEdgeNoise& noise);

// Covariance of a detection's planar position from its range-bearing noise, J R Jᵀ, plus the
// floor σ_f² I.
Eigen::Matrix2d DetectionCovariance(const mapping::RangeBearing& rb, const mapping::ContextSensorNoise& noise,
                                    double floor_m);

// A detection seen from 'offset' (the camera's pose in the keyframe's frame: the robot moved a
// little since the keyframe's scan), as a point and its covariance in the keyframe's frame.
struct KeyframeDetection {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
};
KeyframeDetection DetectionInKeyframe(const Eigen::Vector3d& position_in_robot, const frontend::Pose2& offset,
                                      const mapping::ContextSensorNoise& noise, double floor_m);

// The pose of 'trajectory' at time 't', linear between the frames around it ('frame' is the frame
// that delivered a detection made at 't', so t lies between it and the frame before).
frontend::Pose2 PoseAtTime(const std::vector<frontend::StampedPose>& trajectory, std::size_t frame, double t);

}  // namespace contextslam::backend
