#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "frontend/input_error.h"

namespace contextslam::frontend::perception {

// Pinhole intrinsics of an undistorted (rectified) image, in pixels.
struct CameraIntrinsics {
  double fx = 0.0, fy = 0.0;  // focal lengths
  double cx = 0.0, cy = 0.0;  // principal point
  int width = 0, height = 0;  // image size
};

// Where the camera sits on the robot: its position in the robot frame (x forward, y left,
// z up, metres) and its heading as roll, pitch, yaw (radians, applied yaw-pitch-roll about
// the robot's axes). All zero is a camera at the robot's origin looking forward, upright.
struct CameraMounting {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
};

struct CameraModel {
  CameraIntrinsics intrinsics;
  CameraMounting mounting;

  // The transform from the camera's optical frame (z forward, x right, y down) to the robot
  // frame (x forward, y left, z up).
  Eigen::Isometry3d RobotFromOptical() const;

  // The point 'depth_m' along the optical axis in front of pixel ('u', 'v'), in the robot
  // frame. 'depth_m' is the z of the optical frame, as registered depth images store it.
  Eigen::Vector3d BackProject(double u, double v, double depth_m) const;
};

// Reads a camera YAML file: either flat keys `fx, fy, cx, cy, width, height`, or the ROS
// camera_info layout (`image_width`, `image_height`, `camera_matrix: {data: [9 numbers]}`).
// An optional `mounting: {x, y, z, roll, pitch, yaw}` places the camera on the robot.
// Errors name the file and the missing or bad key.
Result<CameraModel> ReadCameraModel(const std::string& path);

}  // namespace contextslam::frontend::perception
