#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "eval/wall_bitmap.h"
#include "frontend/pose2.h"

namespace contextslam::eval {

// A simulated world as described by a world file, version 1 (DESIGN.md, "World file"). World
// frame: metres, x right, y up, angles in radians counter-clockwise from +x.

// Lidar settings (sensors.lidar): 'beams' beams evenly spread over 'fov_rad', centred on the
// robot's heading; Gaussian range noise of standard deviation 'sigma_m'; 'rate_hz' scans/s.
struct LidarSettings {
  double fov_rad = 4.712;
  int beams = 271;
  double max_range_m = 10.0;
  double sigma_m = 0.01;
  double rate_hz = 10.0;
};

// Odometry noise (sensors.odometry): alpha1..alpha4 of the odometry motion model of
// Probabilistic Robotics (Table 5.6), see eval/odometry_noise.h.
struct OdometrySettings {
  double alpha[4] = {0.05, 0.01, 0.05, 0.01};
};

// The context (text) camera (sensors.context), Section 5.1 of the paper: text within
// 'max_range_m' and 'max_bearing_rad' of the heading and in line of sight is seen at 'rate_hz'
// frames/s, with Gaussian noise on range (sigma_r_m) and bearing (sigma_theta_rad).
// 'false_rate' is the probability per frame of one false detection, 'misread_rate' the
// probability per detection that one character is read wrong.
struct ContextSettings {
  double max_range_m = 3.0;
  double max_bearing_rad = 1.0;
  double sigma_r_m = 0.015;
  double sigma_theta_rad = 0.025;
  double rate_hz = 2.0;
  double false_rate = 0.0;
  double misread_rate = 0.0;
};

// The product (AprilTag) camera (sensors.product_camera).
struct ProductCameraSettings {
  double max_range_m = 1.5;
  double max_bearing_rad = 0.6;
};

struct SensorSettings {
  LidarSettings lidar;
  OdometrySettings odometry;
  ContextSettings context;
  ProductCameraSettings product_camera;
};

struct RobotSettings {
  frontend::Pose2 start;
  Eigen::Vector2d home_m = Eigen::Vector2d::Zero();  // defaults to start
  double radius_m = 0.25;
  double speed_mps = 0.4;
};

// A single piece of text at a fixed world position (z is the height above the floor).
struct TextLandmark {
  std::string text;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

struct RandomLandmarks {
  int count = 0;
  int length = 6;
};

// A two-sided aisle sign; each of its texts is a landmark at the sign's position.
struct Sign {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;  // direction of the sign's face normal
  std::vector<std::string> texts;
};

// A product on a shelf face, marked by an AprilTag.
struct Product {
  std::string name;
  std::string category;
  int tag = 0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
};

// A moving person: either on a circle (centre, radius, speed; phase in radians at t = 0) or a
// walker going along its waypoints and back again at 'speed_mps'.
struct PersonPath {
  enum class Type { kCircle, kWalker };
  Type type = Type::kCircle;
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double radius_m = 0.5;
  double phase_rad = 0.0;
  std::vector<Eigen::Vector2d> waypoints_m;
  double speed_mps = 0.5;
};

struct RandomPeople {
  int count = 0;
  double max_radius_m = 1.0;
  double max_speed_mps = 1.0;
};

struct World {
  std::string file;   // the world file it was read from ("" when built in code)
  std::string name;   // file name without folder and extension
  std::string image;  // the bitmap's path as written in the file
  WallBitmap walls;
  RobotSettings robot;
  std::vector<std::vector<Eigen::Vector2d>> routes;
  std::vector<TextLandmark> landmarks;
  RandomLandmarks random_landmarks;
  std::vector<Sign> signs;
  std::vector<Product> products;
  std::vector<PersonPath> people;
  RandomPeople random_people;
  SensorSettings sensors;
};

}  // namespace contextslam::eval
