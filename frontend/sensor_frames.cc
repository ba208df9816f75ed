#include "frontend/sensor_frames.h"

namespace contextslam::frontend {

std::vector<SensorFrame> BuildSensorFrames(const CarmenLog& log) {
  std::vector<SensorFrame> frames;
  std::vector<ContextObservation> pending_context;
  const CarmenOdometry* last_odometry = nullptr;
  for (const CarmenMessage& message : log.messages) {
    if (const auto* context = std::get_if<CarmenContext>(&message)) {
      pending_context.insert(pending_context.end(), context->observations.begin(),
                             context->observations.end());
    } else if (const auto* odometry = std::get_if<CarmenOdometry>(&message)) {
      last_odometry = odometry;
    } else if (const auto* laser = std::get_if<CarmenLaser>(&message)) {
      SensorFrame frame;
      frame.timestamp_s = laser->stamp.timestamp_s;
      frame.scan = laser->scan;
      frame.odometry.timestamp_s = laser->stamp.timestamp_s;
      frame.odometry.pose = laser->robot_pose;
      if (last_odometry != nullptr) {
        frame.odometry.tv_mps = last_odometry->odometry.tv_mps;
        frame.odometry.rv_radps = last_odometry->odometry.rv_radps;
      }
      frame.context = std::move(pending_context);
      pending_context.clear();
      frames.push_back(std::move(frame));
    }
  }
  return frames;
}

std::vector<CarmenTruePose> TruePoses(const CarmenLog& log) {
  std::vector<CarmenTruePose> poses;
  for (const CarmenMessage& message : log.messages) {
    if (const auto* truth = std::get_if<CarmenTruePose>(&message)) poses.push_back(*truth);
  }
  return poses;
}

}  // namespace contextslam::frontend
