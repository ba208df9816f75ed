#include "frontend/odometry_repair.h"

namespace contextslam::frontend {

std::size_t MirrorUnsignedReversing(std::vector<SensorFrame>* frames) {
  std::size_t mirrored = 0;
  Pose2 previous_raw;
  for (std::size_t i = 0; i < frames->size(); ++i) {
    Odometry& odometry = (*frames)[i].odometry;
    const Pose2 raw = odometry.pose;
    if (i > 0) {
      Pose2 step = previous_raw.Between(raw);
      const bool contradicts_velocity = odometry.tv_mps < 0.0 && step.x_m > 0.0;
      if (contradicts_velocity) {
        step = Pose2(-step.x_m, -step.y_m, step.theta_rad);
        ++mirrored;
      }
      if (mirrored > 0) odometry.pose = (*frames)[i - 1].odometry.pose.Compose(step);
    }
    previous_raw = raw;
  }
  return mirrored;
}

}  // namespace contextslam::frontend
