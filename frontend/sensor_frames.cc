#include "frontend/sensor_frames.h"

#include "frontend/sensor_frame_builder.h"

namespace contextslam::frontend {

namespace {

// One frame per laser message of 'log'; 'take_scan(laser)' gives the frame its scan.
template <typename Log, typename TakeScan>
std::vector<SensorFrame> BuildFrames(Log& log, TakeScan&& take_scan) {
  std::vector<SensorFrame> frames;
  SensorFrameBuilder builder;
  for (auto& message : log.messages) {
    if (const auto* context = std::get_if<CarmenContext>(&message)) {
      builder.AddContext(*context);
    } else if (const auto* odometry = std::get_if<CarmenOdometry>(&message)) {
      builder.AddOdometry(*odometry);
    } else if (auto* laser = std::get_if<CarmenLaser>(&message)) {
      frames.push_back(builder.MakeFrame(*laser, take_scan(*laser)));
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
