#include "mapping/context_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace contextslam::mapping {

std::optional<std::size_t> ContextMap::Associate(const std::string& text, const RangeBearing& measured,
                                                 const frontend::Pose2& pose, const ContextMapOptions& options) const {
  std::optional<std::size_t> best;
  double best_distance = options.gate_mahalanobis_squared;
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    if (landmarks_[i].text != text) continue;
    const double d2 = landmarks_[i].MahalanobisSquared(measured, pose, options.noise);
    if (d2 < best_distance) {
      best_distance = d2;
      best = i;
    }
  }
  return best;
}

double ContextMap::LogLikelihood(const std::vector<frontend::ContextObservation>& observations,
                                 const frontend::Pose2& pose, const ContextMapOptions& options) const {
  double sum = 0.0;
  for (const auto& o : observations) {
    const RangeBearing measured = ToRangeBearing(o.position_m);
    if (const auto match = Associate(o.text, measured, pose, options)) {
      sum += landmarks_[*match].LogLikelihood(measured, pose, options.noise);
      continue;
    }
    const double p = options.same_landmark_probability;
    double same = -std::numeric_limits<double>::infinity();  // the likeliest landmark of the text
    if (p > 0.0) {
      for (const ContextLandmark& landmark : landmarks_) {
        if (landmark.text == o.text) same = std::max(same, landmark.LogLikelihood(measured, pose, options.noise));
      }
    }
    if (same == -std::numeric_limits<double>::infinity()) {
      sum += options.new_landmark_log_likelihood;
      continue;
    }
    // log(p e^same + (1 - p) e^new), without underflow
    const double other = std::log1p(-p) + options.new_landmark_log_likelihood;
    const double top = std::max(std::log(p) + same, other);
    sum += top + std::log(std::exp(std::log(p) + same - top) + std::exp(other - top));
  }
  return sum;
}

void ContextMap::Update(const std::vector<frontend::ContextObservation>& observations, const frontend::Pose2& pose,
                        const ContextMapOptions& options) {
  for (const auto& o : observations) {
    const RangeBearing measured = ToRangeBearing(o.position_m);
    if (const auto match = Associate(o.text, measured, pose, options)) {
      landmarks_[*match].Update(measured, pose, options.noise);
      continue;
    }
    ContextLandmark started = ContextLandmark::Initialize(o.text, measured, pose, options.noise);
    const bool near_same_text = std::any_of(landmarks_.begin(), landmarks_.end(), [&](const ContextLandmark& l) {
      return l.text == o.text && (l.mean_m - started.mean_m).norm() < options.min_same_text_separation_m;
    });
    if (!near_same_text) landmarks_.push_back(std::move(started));
  }
}

std::string ContextMapOptions::Validate() const {
  if (!(noise.sigma_range_m > 0.0)) return "noise.sigma_range_m must be positive";
  if (!(noise.sigma_bearing_rad > 0.0)) return "noise.sigma_bearing_rad must be positive";
  if (!(gate_mahalanobis_squared > 0.0)) return "gate_mahalanobis_squared must be positive";
  if (!(same_landmark_probability >= 0.0 && same_landmark_probability < 1.0)) {
    return "same_landmark_probability must be in [0, 1)";
  }
  if (!(min_same_text_separation_m >= 0.0 && min_same_text_separation_m <= 100.0)) {
    return "min_same_text_separation_m must be in [0, 100]";
  }
  return "";
}

}  // namespace contextslam::mapping
