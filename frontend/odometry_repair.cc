#include "frontend/odometry_repair.h"

namespace contextslam::frontend {

void UnsignedReversingMirror::Apply(SensorFrame* frame) {
  Odometry& odometry = frame->odometry;
  const Pose2 raw = odometry.pose;
  if (started_) {
    Pose2 step = previous_raw_.Between(raw);
    const bool contradicts_velocity = odometry.tv_mps < 0.0 && step.x_m > 0.0;
    if (contradicts_velocity) {
      step = Pose2(-step.x_m, -step.y_m, step.theta_rad);
      ++mirrored_;
    }
    if (mirrored_ > 0) odometry.pose = previous_repaired_.Compose(step);
  }
  started_ = true;
  previous_raw_ = raw;
  previous_repaired_ = odometry.pose;
}

std::size_t MirrorUnsignedReversing(std::vector<SensorFrame>* frames) {
  UnsignedReversingMirror mirror;
  for (SensorFrame& frame : *frames) mirror.Apply(&frame);
  return mirror.mirrored();
}

}  // namespace contextslam::frontend
