#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "eval/product_camera.h"
#include "eval/world.h"
#include "frontend/carmen_log.h"
#include "frontend/pose2.h"
#include "frontend/sensor_frame.h"

namespace contextslam::eval {

struct ClosedLoopOptions {
  std::uint64_t seed = 0;  // the same random streams as Simulate (eval/random_engine.h)
  double step_s = 0.01;    // motion integration step
  double odometry_rate_hz = 20.0;
  bool context = true;
  // People: the first 'people' of the world's (its listed ones, then its random ones); unset
  // keeps them all.
  std::optional<int> people;
  std::string host = "contextslam-search";
};

// What the sensors produced during one Step.
struct StepSensors {
  // A frame per scan taken during the step (the scan, the odometry pose at its time, the context
  // observations since the previous scan), as frontend::BuildSensorFrames would make from the
  // log.
  std::vector<frontend::SensorFrame> frames;
  // Product tags in view at the end of the step (robot frame).
  std::vector<ProductSighting> products;
  bool collided = false;  // the robot touched a wall or a person during the step
};

// The simulator as a world the robot acts in: velocity commands in, sensors out. The robot is a
// unicycle integrated at step_s with the odometry noise model of Simulate; people keep moving
// (a walker waits while the robot stands on its way: people do not walk into a robot); scans,
// odometry, context and product sightings come at the world's rates. Everything is recorded as
// a CARMEN log with TRUEPOS, as Simulate writes it, so `map` and `eval` replay the run.
class ClosedLoopWorld {
 public:
  ClosedLoopWorld(const World& world, const ClosedLoopOptions& options);

  // Drives with 'command' (limited to the robot's speed) for 'duration_s' of robot time.
  StepSensors Step(double v_mps, double w_radps, double duration_s);

  double time_s() const;
  frontend::Pose2 true_pose() const;
  int collisions() const;          // contacts begun so far (a contact that lasts counts once)
  double distance_m() const;       // driven so far
  const frontend::CarmenLog& log() const;
  const World& world() const;
};

}  // namespace contextslam::eval
