#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frontend/context_observation.h"
#include "mapping/context_ekf.h"

namespace contextslam::mapping {

struct ContextMapOptions {
  ContextSensorNoise noise;
  // Association gate on the squared Mahalanobis distance (χ², 2 dof, 99 %).
  double gate_mahalanobis_squared = 9.21;
  // log density of a detection that starts a new landmark (per m·rad): about uniform over the
  // camera's field (3 m × 2 rad).
  double new_landmark_log_likelihood = -1.8;
  // A detection of a text the particle maps, but outside the gate of every landmark of that
  // text: with this probability it is of the nearest one (the particle's pose is wrong), else a
  // new instance of the text or a misread (the new-landmark density). 0: always the latter, so a
  // particle that disagrees with its own landmarks loses nothing by it.
  double same_landmark_probability = 0.0;
  // A detection outside every gate of its text but within this distance (metres, between where
  // it puts the text and the landmark's mean) of a landmark of that text starts no landmark: the
  // particle's pose is off, not a second sign of the text so close. The detection is left out of
  // the map (its weight is still the new-landmark density). 0: every such detection starts one,
  // and a long run maps each sign again at every pose error past the gate.
  double min_same_text_separation_m = 1.0;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// A particle's set of text landmarks K (Section 3.4): EKFs that may share a text.
class ContextMap {
 public:
  const std::vector<ContextLandmark>& landmarks() const { return landmarks_; }

  // Eq. 11: among the landmarks with the text of 'observation', the one of smallest Mahalanobis
  // distance, if it is inside the gate.
  std::optional<std::size_t> Associate(const std::string& text, const RangeBearing& measured,
                                       const frontend::Pose2& pose, const ContextMapOptions& options) const;

  // log Pr(o_t | K, pose) of Eqs. 9–10: the sum over 'observations' (robot frame) of the
  // associated landmark's log-likelihood, or for a text seen outside the gate the mixture of the
  // nearest same-text landmark's and the new-landmark density (same_landmark_probability), or
  // for a new text the new-landmark constant.
  double LogLikelihood(const std::vector<frontend::ContextObservation>& observations, const frontend::Pose2& pose,
                       const ContextMapOptions& options) const;

  // Updates the associated EKF of each observation or starts a new one (unless a landmark of its
  // text lies within min_same_text_separation_m).
  void Update(const std::vector<frontend::ContextObservation>& observations, const frontend::Pose2& pose,
              const ContextMapOptions& options);

 private:
  std::vector<ContextLandmark> landmarks_;
};

}  // namespace contextslam::mapping
