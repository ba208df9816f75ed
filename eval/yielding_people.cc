#include "eval/yielding_people.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "eval/robot_contact.h"

namespace contextslam::eval {
namespace {

// The gap between the robot's disc and the nearer of a person's two legs.
double LegsClearance(const Circle& a, const Circle& b, const Eigen::Vector2d& robot_m, double robot_radius_m) {
  return std::min((a.center_m - robot_m).norm() - a.radius_m, (b.center_m - robot_m).norm() - b.radius_m) -
         robot_radius_m;
}

}  // namespace

YieldingPeople::YieldingPeople(People people, const Options& options, const WallBitmap* walls)
    : people_(std::move(people)),
      options_(options),
      walls_(walls),
      side_m_(people_.size(), 0.0),
      waited_s_(people_.size(), 0.0),
      waiting_s_(people_.size(), 0.0) {
  people_.Legs(0.0, &legs_);
  for (std::size_t i = 0; i < people_.size(); ++i) bodies_.push_back(people_.BodyPosition(i, 0.0));
}

void YieldingPeople::Advance(double t_s, const Eigen::Vector2d& robot_m, double robot_radius_m) {
  const double dt_s = t_s - t_s_;
  t_s_ = t_s;
  for (std::size_t i = 0; i < people_.size(); ++i) {
    const double clock = t_s - waited_s_[i];
    double heading = 0.0;
    const Eigen::Vector2d body = people_.BodyPosition(i, clock, &heading);
    const Eigen::Vector2d left(-std::sin(heading), std::cos(heading));
    // Stepping aside, away from the robot ahead, and back onto the path once past it.
    const bool ahead = (body - robot_m).norm() < (people_.BodyPosition(i, clock - dt_s) - robot_m).norm();
    const bool near = ahead && (bodies_[i] - robot_m).norm() < options_.pass_distance_m;
    const double target = near ? (left.dot(robot_m - body) > 0.0 ? -1.0 : 1.0) * options_.max_side_step_m : 0.0;
    const double step = options_.side_step_speed_mps * dt_s;
    double side = side_m_[i] + std::clamp(target - side_m_[i], -step, step);
    if (walls_ != nullptr && DiscTouchesWalls(*walls_, body + side * left, options_.body_radius_m)) side = side_m_[i];
    const Eigen::Vector2d next_body = body + side * left;
    // Whether the body, not a swinging leg, comes nearer: a person walking away from the robot
    // never waits for it.
    const bool approaching = (next_body - robot_m).norm() < (bodies_[i] - robot_m).norm();
    std::array<Circle, 2> next = people_.PersonLegs(i, clock);
    for (Circle& leg : next) leg.center_m += side * left;
    const double next_clearance = LegsClearance(next[0], next[1], robot_m, robot_radius_m);
    // Never onto the robot, whatever the body does.
    if ((next_clearance < options_.keep_clear_m && approaching) || next_clearance < 0.0) {
      waited_s_[i] += dt_s;  // stays where it is
      waiting_s_[i] += dt_s;
      const double period = people_.WalkerPeriod(i);
      if (period > 0.0 && waiting_s_[i] >= options_.turn_back_s) {
        // Turns back: its clock jumps to the moment it passes here the other way.
        const double held = std::fmod(t_s - waited_s_[i], period);
        waited_s_[i] = t_s - (period - held);
        waiting_s_[i] = 0.0;
        side_m_[i] = -side_m_[i];  // its left is now the other side
      }
      continue;
    }
    // Swinging legs let a waiting person creep a step now and then; only a clear way ahead
    // ends the wait.
    if (next_clearance >= options_.keep_clear_m) waiting_s_[i] = 0.0;
    legs_[2 * i] = next[0];
    legs_[2 * i + 1] = next[1];
    bodies_[i] = next_body;
    side_m_[i] = side;  // kept only with the step taken
  }
}

}  // namespace contextslam::eval
