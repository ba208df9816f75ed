// FusionOptions::Validate (backend/fusion.h).

#include <string>

#include "backend/fusion.h"

namespace contextslam::backend {

std::string FusionOptions::Validate() const {
  if (std::string invalid = keyframes.Validate(); !invalid.empty()) return "keyframes." + invalid;
  if (std::string invalid = relative.Validate(); !invalid.empty()) return "relative." + invalid;
  if (!(degenerate_match_floor > 0.0 && degenerate_match_floor <= 1.0))
    return "degenerate_match_floor must lie in (0, 1]";
  if (std::string invalid = odometry.Validate(); !invalid.empty()) return "odometry." + invalid;
  if (!(odometry_scale_min > 0.0)) return "odometry_scale_min must be positive";
  if (!(odometry_scale_min <= odometry_scale_max)) return "odometry_scale_min must not be above odometry_scale_max";
  if (std::string invalid = submaps.Validate(); !invalid.empty()) return "submaps." + invalid;
  if (std::string invalid = scan_closures.Validate(); !invalid.empty()) return "scan_closures." + invalid;
  if (std::string invalid = context.Validate(); !invalid.empty()) return "context." + invalid;
  if (!(detection_floor_m >= 0.0)) return "detection_floor_m must not be negative";
  if (resolve_every_keyframes < 0) return "resolve_every_keyframes must not be negative";
  if (resolve_iterations < 0) return "resolve_iterations must not be negative";
  if (online_resolve_every_keyframes < 0) return "online_resolve_every_keyframes must not be negative";
  if (!(online_revisit_radius_m >= 0.0 && online_revisit_radius_m <= 100.0))
    return "online_revisit_radius_m must lie in [0, 100]";
  if (!(online_revisit_heading_rad >= 0.0 && online_revisit_heading_rad <= 3.15))
    return "online_revisit_heading_rad must lie in [0, 3.15]";
  if (online_lifelong_window_keyframes < 1) return "online_lifelong_window_keyframes must be at least 1";
  if (online_lifelong_detections_per_landmark < 2) return "online_lifelong_detections_per_landmark must be at least 2";
  if (!(online_lifelong_same_text_separation_m >= 0.0 && online_lifelong_same_text_separation_m <= 100.0)) {
    return "online_lifelong_same_text_separation_m must lie in [0, 100]";
  }
  if (std::string invalid = solver.Validate(); !invalid.empty()) return "solver." + invalid;
  if (!(outlier_chi2_pose > 0.0)) return "outlier_chi2_pose must be positive";
  if (!(outlier_chi2_landmark > 0.0)) return "outlier_chi2_landmark must be positive";
  return "";
}

}  // namespace contextslam::backend
