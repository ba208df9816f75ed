#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "eval/lidar_simulator.h"
#include "eval/world.h"

namespace contextslam::eval {

// Leg geometry of a simulated person, metres.
struct LegOptions {
  double leg_radius_m = 0.06;
  double leg_separation_m = 0.3;    // distance between the two legs, side by side
  double stride_length_m = 0.7;     // distance walked per full gait cycle
  double swing_amplitude_m = 0.15;  // how far each leg swings ahead of / behind the body
};

// Moving people (Section 5.1: circle movers; walkers for the store), each seen by the lidar as
// two legs. A person's body position follows its PersonPath; the legs stand
// leg_separation_m apart across the walking direction and swing in opposite phase along it,
// one gait cycle per stride_length_m walked, so scans show two moving leg circles.
class People {
 public:
  People(std::vector<PersonPath> paths, const LegOptions& options = LegOptions());

  // The body centre (world frame, metres) and walking direction (radians) of person 'i' at
  // time 't_s' (seconds since the start).
  Eigen::Vector2d BodyPosition(std::size_t i, double t_s, double* heading_rad = nullptr) const;

  // The two leg circles of person 'i' at time 't_s' of its own walk.
  std::array<Circle, 2> PersonLegs(std::size_t i, double t_s) const;

  // Every leg circle at time 't_s' (two per person, in person order).
  std::vector<Circle> Legs(double t_s) const;
  void Legs(double t_s, std::vector<Circle>* legs) const;

  std::size_t size() const { return paths_.size(); }
  const std::vector<PersonPath>& paths() const { return paths_; }

  // A walker's time out along its path and back (its position at t and at period − t is the
  // same, walked the other way); 0 for a person on a circle, or a walker that stands.
  double WalkerPeriod(std::size_t i) const;

 private:
  // Body position and heading after walking 'distance_m' along walker path 'i'.
  Eigen::Vector2d WalkerPosition(std::size_t i, double distance_m, double* heading_rad) const;

  std::vector<PersonPath> paths_;
  std::vector<std::vector<double>> walker_cumulative_m_;  // per walker: distance at each waypoint
  LegOptions options_;
};

}  // namespace contextslam::eval
