#include "frontend/perception/camera_model.h"

#include <filesystem>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace contextslam::frontend::perception {
namespace {

// Reads node[key] as a number into 'value'; the reason on failure, "" on success.
std::string ReadNumber(const YAML::Node& node, const std::string& key, double& value) {
  const YAML::Node field = node[key];
  if (!field) return "missing key '" + key + "'";
  try {
    value = field.as<double>();
  } catch (const YAML::Exception&) {
    return "key '" + key + "' is not a number";
  }
  return "";
}

std::string ReadIntrinsics(const YAML::Node& root, CameraIntrinsics& k) {
  double width = 0, height = 0;
  std::string reason;
  if (root["camera_matrix"]) {  // ROS camera_info layout
    std::vector<double> m;
    try {
      m = root["camera_matrix"]["data"].as<std::vector<double>>();
    } catch (const YAML::Exception&) {
      return "key 'camera_matrix.data' is not a list of numbers";
    }
    if (m.size() != 9) return "key 'camera_matrix.data' needs 9 numbers";
    k.fx = m[0], k.cx = m[2], k.fy = m[4], k.cy = m[5];
    if (!(reason = ReadNumber(root, "image_width", width)).empty()) return reason;
    if (!(reason = ReadNumber(root, "image_height", height)).empty()) return reason;
  } else {
    for (auto [key, value] : {std::pair{"fx", &k.fx}, {"fy", &k.fy}, {"cx", &k.cx}, {"cy", &k.cy}}) {
      if (!(reason = ReadNumber(root, key, *value)).empty()) return reason;
    }
    if (!(reason = ReadNumber(root, "width", width)).empty()) return reason;
    if (!(reason = ReadNumber(root, "height", height)).empty()) return reason;
  }
  if (!(k.fx > 0) || !(k.fy > 0)) return "focal lengths fx and fy must be positive";
  if (!(width >= 1) || !(height >= 1)) return "image width and height must be positive";
  k.width = static_cast<int>(width);
  k.height = static_cast<int>(height);
  return "";
}

std::string ReadMounting(const YAML::Node& root, CameraMounting& mounting) {
  const YAML::Node node = root["mounting"];
  if (!node) return "";
  if (!node.IsMap()) return "key 'mounting' must be a map of x, y, z, roll, pitch, yaw";
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    double* target = key == "x"       ? &mounting.position_m.x()
                     : key == "y"     ? &mounting.position_m.y()
                     : key == "z"     ? &mounting.position_m.z()
                     : key == "roll"  ? &mounting.roll_rad
                     : key == "pitch" ? &mounting.pitch_rad
                     : key == "yaw"   ? &mounting.yaw_rad
                                      : nullptr;
    if (target == nullptr) return "unknown key 'mounting." + key + "'";
    const std::string reason = ReadNumber(node, key, *target);
    if (!reason.empty()) return "mounting: " + reason;
  }
  return "";
}

}  // namespace

Eigen::Isometry3d CameraModel::RobotFromOptical() const {
  // Optical axes in the camera body frame (x forward, y left, z up): z_opt = x, x_opt = -y,
  // y_opt = -z.
  Eigen::Matrix3d body_from_optical;
  body_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Matrix3d robot_from_body = (Eigen::AngleAxisd(mounting.yaw_rad, Eigen::Vector3d::UnitZ()) *
                                           Eigen::AngleAxisd(mounting.pitch_rad, Eigen::Vector3d::UnitY()) *
                                           Eigen::AngleAxisd(mounting.roll_rad, Eigen::Vector3d::UnitX()))
                                              .toRotationMatrix();
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = robot_from_body * body_from_optical;
  transform.translation() = mounting.position_m;
  return transform;
}

Eigen::Vector3d CameraModel::BackProject(double u, double v, double depth_m) const {
  const Eigen::Vector3d optical((u - intrinsics.cx) / intrinsics.fx * depth_m,
                                (v - intrinsics.cy) / intrinsics.fy * depth_m, depth_m);
  return RobotFromOptical() * optical;
}

Result<CameraModel> ReadCameraModel(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) return InputError{path, 0, "no such file"};
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return InputError{path, static_cast<std::size_t>(e.mark.line + 1), "not valid YAML: " + e.msg};
  }
  if (!root.IsMap()) return InputError{path, 0, "expected a map of camera parameters"};
  CameraModel model;
  std::string reason = ReadIntrinsics(root, model.intrinsics);
  if (reason.empty()) reason = ReadMounting(root, model.mounting);
  if (!reason.empty()) return InputError{path, 0, reason};
  return model;
}

}  // namespace contextslam::frontend::perception
