#pragma once

#include <cstddef>
#include <sstream>
#include <string>
#include <utility>

#include "eval/world.h"
#include "frontend/carmen_log.h"

namespace contextslam::eval {

// Whether a stream of 'rate_hz' messages is due at clock 't_s', 'count' messages having been
// sent: the simulators send the count-th message once the clock reaches count / rate.
inline bool Due(double t_s, std::size_t count, double rate_hz) {
  return t_s + 1e-9 >= static_cast<double>(count) / rate_hz;
}

// A number as a log's PARAM line writes it (the stream's shortest default form).
inline std::string ParamNumber(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

// The ROBOTLASER1 message both simulators write for 'scan': the laser at the robot centre, robot
// and laser pose the odometry's, the lidar's range and accuracy, the commanded velocities.
inline frontend::CarmenLaser RobotLaserMessage(const frontend::MessageStamp& stamp, frontend::LaserScan scan,
                                               const frontend::Pose2& odometry, const LidarSettings& lidar,
                                               double v_mps, double w_radps) {
  frontend::CarmenLaser m;
  m.type = frontend::LaserMessageType::kRobotLaser1;
  m.stamp = stamp;
  m.scan = std::move(scan);
  m.robot_pose = odometry;
  m.recorded_laser_pose = odometry;
  m.recorded_max_range_m = lidar.max_range_m;
  m.accuracy = lidar.sigma_m;
  m.laser_tv = v_mps;
  m.laser_rv = w_radps;
  return m;
}

}  // namespace contextslam::eval
