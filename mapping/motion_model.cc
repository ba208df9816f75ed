#include "mapping/motion_model.h"

#include <cmath>

namespace contextslam::mapping {
namespace {

// Keeps the prior proper for a robot standing still.
constexpr double kMinStdDevM = 0.002;
constexpr double kMinStdDevRad = 0.002;

}  // namespace

Eigen::Vector3d MotionModel::NoiseStdDev(const frontend::Pose2& delta) const {
  const double dx = std::abs(delta.x_m), dy = std::abs(delta.y_m);
  const double dtheta = std::abs(delta.theta_rad);
  // As GMapping's drawFromMotion: sideways noise a third of the forward one.
  const double sxy = 0.3 * options_.srr;
  return {std::max(kMinStdDevM, options_.srr * dx + options_.srt * dtheta + sxy * dy),
          std::max(kMinStdDevM, options_.srr * dy + options_.srt * dtheta + sxy * dx),
          std::max(kMinStdDevRad, options_.stt * dtheta + options_.str * std::hypot(dx, dy))};
}

frontend::Pose2 MotionModel::Sample(const frontend::Pose2& pose, const frontend::Pose2& delta,
                                    std::mt19937_64& rng) const {
  const Eigen::Vector3d sigma = NoiseStdDev(delta);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  const double nx = gaussian(rng) * sigma.x();
  const double ny = gaussian(rng) * sigma.y();
  const double nt = gaussian(rng) * sigma.z();
  return pose.Compose(frontend::Pose2(delta.x_m + nx, delta.y_m + ny, delta.theta_rad + nt));
}

double MotionModel::LogPrior(const frontend::Pose2& x, const frontend::Pose2& pose,
                             const frontend::Pose2& delta) const {
  const Eigen::Vector3d sigma = NoiseStdDev(delta);
  const frontend::Pose2 moved = pose.Between(x);
  const double ex = (moved.x_m - delta.x_m) / sigma.x();
  const double ey = (moved.y_m - delta.y_m) / sigma.y();
  const double et = frontend::NormalizeAngle(moved.theta_rad - delta.theta_rad) / sigma.z();
  return -0.5 * (ex * ex + ey * ey + et * et);
}

std::string MotionModelOptions::Validate() const {
  if (!(srr >= 0)) return "srr must not be negative";
  if (!(srt >= 0)) return "srt must not be negative";
  if (!(str >= 0)) return "str must not be negative";
  if (!(stt >= 0)) return "stt must not be negative";
  return "";
}

}  // namespace contextslam::mapping
