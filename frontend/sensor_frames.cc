#include "frontend/sensor_frames.h"

namespace contextslam::frontend {

namespace {

// One frame per laser message of 'log'; 'take_scan(laser)' gives the frame its scan.
template <typename Log, typename TakeScan>
std::vector<SensorFrame> BuildFrames(Log& log, TakeScan&& take_scan) {
  std::vector<SensorFrame> frames;
  std::vector<ContextObservation> pending_context;
  const CarmenOdometry* last_odometry = nullptr;
  for (auto& message : log.messages) {
    if (const auto* context = std::get_if<CarmenContext>(&message)) {
      pending_context.insert(pending_context.end(), context->observations.begin(), context->observations.end());
    } else if (const auto* odometry = std::get_if<CarmenOdometry>(&message)) {
      last_odometry = odometry;
    } else if (auto* laser = std::get_if<CarmenLaser>(&message)) {
      SensorFrame frame;
      frame.timestamp_s = laser->stamp.timestamp_s;
      frame.scan = take_scan(*laser);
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

}  // namespace

std::vector<SensorFrame> BuildSensorFrames(const CarmenLog& log) {
  return BuildFrames(log, [](const CarmenLaser& laser) { return laser.scan; });
}

std::vector<SensorFrame> BuildSensorFrames(CarmenLog&& log) {
  return BuildFrames(log, [](CarmenLaser& laser) { return std::move(laser.scan); });
}

std::vector<CarmenTruePose> TruePoses(const CarmenLog& log) {
  std::vector<CarmenTruePose> poses;
  for (const CarmenMessage& message : log.messages) {
    if (const auto* truth = std::get_if<CarmenTruePose>(&message)) poses.push_back(*truth);
  }
  return poses;
}

}  // namespace contextslam::frontend
