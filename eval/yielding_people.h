#pragma once

#include <vector>

#include <Eigen/Core>

#include "eval/lidar_simulator.h"
#include "eval/people.h"

namespace contextslam::eval {

// People who give way to the robot. Each person walks on its own clock (the time of its walk in
// People), which stands still while the person waits: a person whose next position would bring
// a leg closer than 'keep_clear_m' to the robot's disc, and closer than it is now, waits, so
// people never walk into the robot (one that is already close may still step away). Without a
// robot in the way every clock is the simulation time, as in the offline simulator.
class YieldingPeople {
 public:
  YieldingPeople(People people, double keep_clear_m);

  // Moves everyone on to time 't_s' (not earlier than the previous call), except those who would
  // come too close to the robot's disc of 'robot_radius_m' around 'robot_m'.
  void Advance(double t_s, const Eigen::Vector2d& robot_m, double robot_radius_m);

  // Every leg circle now (two per person, in person order).
  const std::vector<Circle>& legs() const { return legs_; }
  std::size_t size() const { return people_.size(); }
  // Person 'i''s clock: the time so far minus the time it waited.
  double clock_s(std::size_t i) const { return t_s_ - waited_s_[i]; }

 private:
  People people_;
  double keep_clear_m_;
  double t_s_ = 0.0;
  std::vector<double> waited_s_;
  std::vector<Circle> legs_;
};

}  // namespace contextslam::eval
