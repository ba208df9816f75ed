#include "eval/yielding_people.h"

#include <algorithm>
#include <array>
#include <utility>

namespace contextslam::eval {
namespace {

// The gap between the robot's disc and the nearer of a person's two legs.
double LegsClearance(const Circle& a, const Circle& b, const Eigen::Vector2d& robot_m, double robot_radius_m) {
  return std::min((a.center_m - robot_m).norm() - a.radius_m, (b.center_m - robot_m).norm() - b.radius_m) -
         robot_radius_m;
}

}  // namespace

YieldingPeople::YieldingPeople(People people, double keep_clear_m)
    : people_(std::move(people)), keep_clear_m_(keep_clear_m), waited_s_(people_.size(), 0.0) {
  people_.Legs(0.0, &legs_);
}

void YieldingPeople::Advance(double t_s, const Eigen::Vector2d& robot_m, double robot_radius_m) {
  const double dt_s = t_s - t_s_;
  t_s_ = t_s;
  for (std::size_t i = 0; i < people_.size(); ++i) {
    const std::array<Circle, 2> next = people_.PersonLegs(i, t_s - waited_s_[i]);
    const double next_clearance = LegsClearance(next[0], next[1], robot_m, robot_radius_m);
    if (next_clearance < keep_clear_m_ &&
        next_clearance < LegsClearance(legs_[2 * i], legs_[2 * i + 1], robot_m, robot_radius_m)) {
      waited_s_[i] += dt_s;  // stays where it is
      continue;
    }
    legs_[2 * i] = next[0];
    legs_[2 * i + 1] = next[1];
  }
}

}  // namespace contextslam::eval
