#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "eval/context_camera.h"
#include "eval/lidar_simulator.h"
#include "eval/odometry_noise.h"
#include "eval/product_camera.h"
#include "eval/route_follower.h"
#include "eval/world.h"
#include "eval/world_population.h"
#include "eval/yielding_people.h"
#include "frontend/carmen_log.h"
#include "frontend/pose2.h"
#include "frontend/sensor_frame.h"
#include "frontend/sensor_frame_builder.h"

namespace contextslam::eval {

struct ClosedLoopOptions {
  std::uint64_t seed = 0;  // the same random streams as Simulate (eval/random_engine.h)
  double step_s = 0.01;    // motion integration step
  double odometry_rate_hz = 20.0;
  bool context = true;
  // People: the first 'people' of the world's (its listed ones, then its random ones); unset
  // keeps them all.
  std::optional<int> people;
  // Record everything as a CARMEN log (log()). Off for runs of hours, whose log would hold
  // gigabytes: log() then stays empty.
  bool record_log = true;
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

// Commands turning faster than this are limited to it, rad/s.
constexpr double kMaxTurnRateRadps = 1.5;

// How close (the gap between leg and robot, metres) a walker comes before it waits.
constexpr double kPersonKeepClearM = 0.05;

// The simulator as a world the robot acts in: velocity commands in, sensors out. The robot is a
// unicycle integrated at step_s with the odometry noise model of Simulate; people keep moving
// (a walker waits while the robot stands on its way: people do not walk into a robot); scans,
// odometry, context and product sightings come at the world's rates. Everything is recorded as
// a CARMEN log with TRUEPOS, as Simulate writes it, so `map` and `eval` replay the run.
class ClosedLoopWorld {
 public:
  ClosedLoopWorld(const World& world, const ClosedLoopOptions& options);
  ClosedLoopWorld(const ClosedLoopWorld&) = delete;  // its people hold its walls
  ClosedLoopWorld& operator=(const ClosedLoopWorld&) = delete;

  // Drives with 'command' (limited to the robot's speed and kMaxTurnRateRadps) for 'duration_s' of
  // robot time (rounded to whole step_s).
  StepSensors Step(double v_mps, double w_radps, double duration_s);

  double time_s() const;
  frontend::Pose2 true_pose() const;
  int collisions() const;                  // contacts begun so far (a contact that lasts counts once)
  double distance_m() const;               // driven so far
  const frontend::CarmenLog& log() const;  // empty without ClosedLoopOptions::record_log
  const World& world() const;
  std::size_t people() const;  // the people walking in it (after ClosedLoopOptions::people)

 private:
  ClosedLoopWorld(const World& world, const ClosedLoopOptions& options, Population population);

  // One substep of 'command_': moves the robot unless it would touch a wall or a leg (then
  // returns true), then the people, then the odometry.
  bool MoveOneStep();
  // Writes the messages due at the current time and makes a frame of the scan among them.
  void EmitDueMessages();
  void Record(frontend::CarmenMessage message);  // into log_, with record_log

  World world_;
  ClosedLoopOptions options_;
  std::mt19937_64 lidar_rng_;
  std::mt19937_64 odometry_rng_;
  std::mt19937_64 context_rng_;
  YieldingPeople people_;
  ContextCamera context_camera_;
  ProductCamera product_camera_;
  LidarSimulator lidar_;
  OdometryNoise odometry_;
  frontend::Pose2 true_pose_;
  VelocityCommand command_;
  std::size_t k_ = 0;  // substeps so far; the time is k_ * step_s, as in the offline simulator
  std::size_t odometry_messages_ = 0;
  std::size_t scans_ = 0;
  std::size_t context_frames_ = 0;
  bool in_contact_ = false;
  int collisions_ = 0;
  double distance_m_ = 0.0;
  frontend::CarmenLog log_;
  frontend::SensorFrameBuilder frame_builder_;
  std::vector<frontend::SensorFrame> unreturned_frames_;  // made since the last Step returned
};

}  // namespace contextslam::eval
