#include "eval/context_camera.h"

#include <cmath>

#include "eval/lidar_simulator.h"
#include "eval/visibility.h"

namespace contextslam::eval {
namespace {

constexpr int kAlphabetSize = sizeof(kTextAlphabet) - 1;
constexpr int kFalseTextLength = 6;
constexpr double kFalseMinRangeM = 0.3;

}  // namespace

std::string RandomText(int length, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> pick(0, kAlphabetSize - 1);
  std::string text;
  for (int i = 0; i < length; ++i) text += kTextAlphabet[pick(rng)];
  return text;
}

std::string Misread(const std::string& text, std::mt19937_64& rng) {
  if (text.empty()) return text;
  std::string read = text;
  const std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
  char replacement = text[at];
  std::uniform_int_distribution<int> pick(0, kAlphabetSize - 1);
  while (replacement == text[at]) replacement = kTextAlphabet[pick(rng)];
  read[at] = replacement;
  return read;
}

ContextCamera::ContextCamera(std::vector<TextLandmark> landmarks, const ContextSettings& settings)
    : landmarks_(std::move(landmarks)), settings_(settings) {}

std::vector<std::size_t> ContextCamera::VisibleLandmarks(const WallBitmap& walls,
                                                         const frontend::Pose2& robot_pose) const {
  std::vector<std::size_t> visible;
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    const Eigen::Vector2d p = landmarks_[i].position_m.head<2>();
    if (InFieldOfView(robot_pose, p, settings_.max_range_m, settings_.max_bearing_rad) &&
        HasLineOfSight(walls, robot_pose.Translation(), p)) {
      visible.push_back(i);
    }
  }
  return visible;
}

std::vector<frontend::ContextObservation> ContextCamera::Observe(const WallBitmap& walls,
                                                                 const frontend::Pose2& robot_pose, double timestamp_s,
                                                                 std::mt19937_64& rng) const {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<frontend::ContextObservation> observations;
  for (const std::size_t i : VisibleLandmarks(walls, robot_pose)) {
    const TextLandmark& l = landmarks_[i];
    const Eigen::Vector2d rel = l.position_m.head<2>() - robot_pose.Translation();
    const double range = rel.norm() + settings_.sigma_r_m * unit(rng);
    const double bearing = std::atan2(rel.y(), rel.x()) - robot_pose.theta_rad + settings_.sigma_theta_rad * unit(rng);
    frontend::ContextObservation o;
    o.timestamp_s = timestamp_s;
    o.text = uniform(rng) < settings_.misread_rate ? Misread(l.text, rng) : l.text;
    o.position_m = {range * std::cos(bearing), range * std::sin(bearing), l.position_m.z()};
    observations.push_back(o);
  }
  if (uniform(rng) < settings_.false_rate) {
    // A false detection: random text at a random point of the view, pulled in to the first wall.
    const double bearing = (2.0 * uniform(rng) - 1.0) * settings_.max_bearing_rad;
    double range = kFalseMinRangeM + uniform(rng) * (settings_.max_range_m - kFalseMinRangeM);
    const double hit = CastRayOnWalls(walls, robot_pose.Translation(), robot_pose.theta_rad + bearing, range);
    if (hit != kNoHit) range = std::max(0.0, hit);
    frontend::ContextObservation o;
    o.timestamp_s = timestamp_s;
    o.text = RandomText(kFalseTextLength, rng);
    o.position_m = {range * std::cos(bearing), range * std::sin(bearing), 0.5 + 2.0 * uniform(rng)};
    observations.push_back(o);
  }
  return observations;
}

}  // namespace contextslam::eval
