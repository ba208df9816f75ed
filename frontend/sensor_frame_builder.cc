#include "frontend/sensor_frame_builder.h"

#include <utility>

namespace contextslam::frontend {

void SensorFrameBuilder::AddContext(const CarmenContext& context) {
  pending_context_.insert(pending_context_.end(), context.observations.begin(), context.observations.end());
}

void SensorFrameBuilder::AddOdometry(const CarmenOdometry& odometry) {
  has_odometry_ = true;
  last_tv_mps_ = odometry.odometry.tv_mps;
  last_rv_radps_ = odometry.odometry.rv_radps;
}

SensorFrame SensorFrameBuilder::MakeFrame(const CarmenLaser& laser, LaserScan scan) {
  SensorFrame frame;
  frame.timestamp_s = laser.stamp.timestamp_s;
  frame.scan = std::move(scan);
  frame.odometry.timestamp_s = laser.stamp.timestamp_s;
  frame.odometry.pose = laser.robot_pose;
  if (has_odometry_) {
    frame.odometry.tv_mps = last_tv_mps_;
    frame.odometry.rv_radps = last_rv_radps_;
  }
  frame.context = std::move(pending_context_);
  pending_context_.clear();
  return frame;
}

}  // namespace contextslam::frontend
