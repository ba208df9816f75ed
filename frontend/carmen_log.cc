#include "frontend/carmen_log.h"

namespace contextslam::frontend {

double MessageTime(const CarmenMessage& message) {
  return std::visit([](const auto& m) { return m.stamp.timestamp_s; }, message);
}

std::string MessageName(const CarmenMessage& message) {
  struct Namer {
    std::string operator()(const CarmenOdometry&) const { return "ODOM"; }
    std::string operator()(const CarmenTruePose&) const { return "TRUEPOS"; }
    std::string operator()(const CarmenContext&) const { return "CONTEXT"; }
    std::string operator()(const CarmenLaser& m) const {
      switch (m.type) {
        case LaserMessageType::kFlaser:
          return "FLASER";
        case LaserMessageType::kRlaser:
          return "RLASER";
        case LaserMessageType::kRobotLaser1:
          return "ROBOTLASER1";
        case LaserMessageType::kRawLaser:
          return "RAWLASER" + std::to_string(m.raw_laser_id);
      }
      return "FLASER";
    }
  };
  return std::visit(Namer{}, message);
}

}  // namespace contextslam::frontend
