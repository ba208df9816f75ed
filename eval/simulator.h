#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "eval/world.h"
#include "frontend/carmen_log.h"
#include "frontend/input_error.h"

namespace contextslam::eval {

struct SimulatorOptions {
  int route = 0;           // index into World::routes
  std::uint64_t seed = 0;  // seeds every random stream (eval/random_engine.h)
  // Robot time to simulate, seconds. Unset: drive the route once. Set: stop after this long,
  // driving the route back and forth when it ends earlier.
  std::optional<double> duration_s;
  double step_s = 0.01;                  // motion integration step (odometry noise is drawn per step)
  double odometry_rate_hz = 20.0;        // ODOM messages per second
  double max_duration_s = 4.0 * 3600.0;  // safety stop for a route that is never finished
  bool context = true;                   // write CONTEXT lines
  bool leg_labels = false;               // fill Simulation::leg_hits (the log is the same either way)
  std::string host = "contextslam-sim";
};

// What a simulation produced.
struct SimulationSummary {
  std::size_t scans = 0;
  std::size_t odometry_messages = 0;
  std::size_t context_frames = 0;
  std::size_t context_detections = 0;
  std::size_t people = 0;
  std::size_t landmarks = 0;
  double duration_s = 0.0;
  double distance_m = 0.0;
  bool route_finished = false;
};

// Which leg a beam ended on: person 'person' (an index into the world's people) and its leg 0
// or 1. Walls and no-returns have person == -1.
struct LegHit {
  int person = -1;
  int leg = -1;
};

struct Simulation {
  frontend::CarmenLog log;
  SimulationSummary summary;
  // With SimulatorOptions::leg_labels: per scan (in log order), per beam, what the beam hit.
  std::vector<std::vector<LegHit>> leg_hits;
};

// Drives the robot along route 'options.route' of 'world' (eval/route_follower.h) among its
// people and writes what its sensors see as a CARMEN log, in time order, all stamps in seconds
// from 0: ODOM at odometry_rate_hz (noisy odometry, eval/odometry_noise.h, whose frame starts
// at the true start pose), and at the lidar rate a TRUEPOS (true and odometry pose) followed by
// a ROBOTLASER1 (laser at the robot centre; laser and robot pose are the odometry pose;
// maximum_range = lidar max_range, no-returns at max_range + 1), and at the context camera
// rate a CONTEXT line (eval/context_camera.h), possibly with no detections. People do not block
// the robot. Same world, options and seed give the same log.
// Error: a route index the world does not have.
frontend::Result<Simulation> Simulate(const World& world, const SimulatorOptions& options);

// "3012 scans, 6024 odometry, 601 context frames (412 detections), 301.2 s, 120.4 m"
std::string SummaryText(const SimulationSummary& summary);

}  // namespace contextslam::eval
