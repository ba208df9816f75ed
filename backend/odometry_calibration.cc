#include "backend/odometry_calibration.h"

#include <algorithm>
#include <cmath>

#include "backend/fusion.h"

namespace contextslam::backend {

double OdometryTranslationNoiseScale(const std::vector<frontend::SensorFrame>& frames,
                                     const std::vector<frontend::StampedPose>& filter_trajectory,
                                     const std::vector<std::size_t>& keyframe_frames, const RelativeEdgeNoise& noise,
                                     std::size_t min_pairs) {
  std::vector<frontend::Pose2> odometry, filter;
  for (std::size_t frame : keyframe_frames) {
    odometry.push_back(frames[frame].odometry.pose);
    filter.push_back(filter_trajectory[frame].pose);
  }
  return OdometryTranslationNoiseScale(odometry, filter, noise, min_pairs);
}

double OdometryTranslationNoiseScale(const std::vector<frontend::Pose2>& odometry_at_keyframes,
                                     const std::vector<frontend::Pose2>& filter_at_keyframes,
                                     const RelativeEdgeNoise& noise, std::size_t min_pairs) {
  std::vector<double> whitened;  // |e|² / σ² per keyframe pair
  for (std::size_t k = 1; k < odometry_at_keyframes.size(); ++k) {
    const frontend::Pose2 filter = filter_at_keyframes[k - 1].Between(filter_at_keyframes[k]);
    const frontend::Pose2 odometry = odometry_at_keyframes[k - 1].Between(odometry_at_keyframes[k]);
    const double sigma = noise.sigma_xy_m + noise.sigma_xy_per_m * std::hypot(odometry.x_m, odometry.y_m);
    const double dx = odometry.x_m - filter.x_m, dy = odometry.y_m - filter.y_m;
    whitened.push_back((dx * dx + dy * dy) / (sigma * sigma));
  }
  if (whitened.size() < std::max<std::size_t>(1, min_pairs)) return 1.0;
  const auto middle = whitened.begin() + static_cast<std::ptrdiff_t>(whitened.size() / 2);
  std::nth_element(whitened.begin(), middle, whitened.end());
  return std::sqrt(*middle / (2.0 * std::log(2.0)));
}

}  // namespace contextslam::backend
