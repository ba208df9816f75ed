#pragma once

#include <vector>

#include <Eigen/Core>

#include "eval/lidar_simulator.h"
#include "eval/people.h"
#include "eval/wall_bitmap.h"

namespace contextslam::eval {

// People who give way to the robot. Each person walks on its own clock (the time of its walk in
// People), which stands still while the person waits: a person whose next position would bring
// a leg closer than 'keep_clear_m' to the robot's disc while its body comes nearer waits, so
// people never walk into the robot (one that is already close may still step away). Without a
// robot in the way every clock is the simulation time, as in the offline simulator. A walker
// kept waiting 'turn_back_s' turns back along its path, as a person meeting a robot that stands
// in a narrow aisle would (else the two would wait for each other for ever). Before waiting, a
// person steps aside: one that nears the robot (within 'pass_distance_m') shifts off its path,
// away from the robot, by up to 'max_side_step_m' where the walls leave room, and back once
// past.
class YieldingPeople {
 public:
  struct Options {
    double keep_clear_m = 0.05;
    double turn_back_s = 3.0;
    double pass_distance_m = 1.5;
    double max_side_step_m = 0.6;
    double side_step_speed_mps = 0.4;
    double body_radius_m = 0.25;  // kept off the walls when stepping aside
  };
  // 'walls' (may be null: no room check) must outlive this.
  YieldingPeople(People people, const Options& options, const WallBitmap* walls = nullptr);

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
  Options options_;
  const WallBitmap* walls_;
  double t_s_ = 0.0;
  std::vector<double> side_m_;           // each one's step aside, along the left of its heading
  std::vector<Eigen::Vector2d> bodies_;  // where each one's body stands now (stepped aside)
  std::vector<double> waited_s_;
  std::vector<double> waiting_s_;  // how long each has waited without a step
  std::vector<Circle> legs_;
};

}  // namespace contextslam::eval
