#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace contextslam::frontend {

// One piece of text read by the camera (an aisle sign, a poster) and where it is in the robot
// frame at 'timestamp_s', in metres: x forward, y left, z up (Section 3.2 of the paper).
struct ContextObservation {
  double timestamp_s = 0.0;
  std::string text;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

}  // namespace contextslam::frontend
