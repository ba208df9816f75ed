#include "pipeline/slam_config.h"

#include <map>
#include <optional>

#include <yaml-cpp/yaml.h>

namespace contextslam::pipeline {
namespace {

// Calls visit(section, key, field) for every configuration field: the single list from which
// loading, printing and the report are all made.
template <typename Config, typename Visitor>
void VisitFields(Config& c, Visitor&& visit) {
  visit("log", "max_range_m", c.log.laser.max_range_m);
  visit("log", "min_range_m", c.log.laser.min_range_m);
  visit("log", "reorder_window_s", c.log.reorder_window_s);
  visit("log", "file_order", c.log.file_order);
  visit("log", "strict", c.log.strict);
  visit("log", "skip_bad_lines", c.log.skip_bad_lines);
  visit("log", "mirror_unsigned_reversing", c.mirror_unsigned_reversing);
  visit("grid", "resolution_m", c.grid.resolution_m);
  visit("grid", "log_odds_hit", c.grid.log_odds_hit);
  visit("grid", "log_odds_miss", c.grid.log_odds_miss);
  visit("grid", "log_odds_min", c.grid.log_odds_min);
  visit("grid", "log_odds_max", c.grid.log_odds_max);
  visit("insertion", "max_usable_range_m", c.insertion.max_usable_range_m);
  visit("insertion", "no_return_clear_range_m", c.insertion.no_return_clear_range_m);
  visit("insertion", "min_static_weight", c.insertion.min_static_weight);
  visit("map_image", "occupied_threshold", c.map_image.occupied_threshold);
  visit("map_image", "free_threshold", c.map_image.free_threshold);
  visit("map_image", "margin_cells", c.map_image.margin_cells);
  visit("rbpf", "particles", c.rbpf.particles);
  visit("rbpf", "linear_update_m", c.rbpf.linear_update_m);
  visit("rbpf", "angular_update_rad", c.rbpf.angular_update_rad);
  visit("rbpf", "resample_threshold", c.rbpf.resample_threshold);
  visit("rbpf", "observation_gain", c.rbpf.observation_gain);
  visit("rbpf", "match_between_updates", c.rbpf.match_between_updates);
  visit("rbpf", "max_match_shift_m", c.rbpf.max_match_shift_m);
  visit("rbpf", "max_match_turn_rad", c.rbpf.max_match_turn_rad);
  visit("rbpf", "small_match_shift_m", c.rbpf.small_match_shift_m);
  visit("rbpf", "small_match_turn_rad", c.rbpf.small_match_turn_rad);
  visit("rbpf", "large_match_score_gain", c.rbpf.large_match_score_gain);
  visit("rbpf", "tracking_linear_odometry_reliability", c.rbpf.tracking_linear_odometry_reliability);
  visit("motion", "srr", c.rbpf.motion.srr);
  visit("motion", "srt", c.rbpf.motion.srt);
  visit("motion", "str", c.rbpf.motion.str);
  visit("motion", "stt", c.rbpf.motion.stt);
  visit("matcher", "kernel_size", c.rbpf.matcher.kernel_size);
  visit("matcher", "score_sigma", c.rbpf.matcher.score_sigma);
  visit("matcher", "likelihood_sigma", c.rbpf.matcher.likelihood_sigma);
  visit("matcher", "null_likelihood", c.rbpf.matcher.null_likelihood);
  visit("matcher", "occupied_log_odds", c.rbpf.matcher.occupied_log_odds);
  visit("matcher", "linear_step_m", c.rbpf.matcher.linear_step_m);
  visit("matcher", "angular_step_rad", c.rbpf.matcher.angular_step_rad);
  visit("matcher", "refinements", c.rbpf.matcher.refinements);
  visit("matcher", "linear_odometry_reliability", c.rbpf.matcher.linear_odometry_reliability);
  visit("matcher", "angular_odometry_reliability", c.rbpf.matcher.angular_odometry_reliability);
  visit("matcher", "min_score", c.rbpf.matcher.min_score);
  visit("matcher", "min_beam_spacing_rad", c.rbpf.matcher.min_beam_spacing_rad);
  visit("matcher", "max_range_m", c.rbpf.matcher.max_range_m);
  visit("proposal", "linear_range_m", c.rbpf.proposal.linear_range_m);
  visit("proposal", "linear_step_m", c.rbpf.proposal.linear_step_m);
  visit("proposal", "angular_range_rad", c.rbpf.proposal.angular_range_rad);
  visit("proposal", "angular_step_rad", c.rbpf.proposal.angular_step_rad);
  visit("refinement", "enabled", c.refinement.enabled);
  visit("refinement", "smooth", c.smooth_refinement);
  visit("refinement", "max_shift_m", c.refinement.max_shift_m);
  visit("refinement", "max_turn_rad", c.refinement.max_turn_rad);
  visit("refinement", "linear_odometry_reliability", c.refinement.linear_odometry_reliability);
  visit("refinement", "linear_step_m", c.refinement.linear_step_m);
  visit("refinement", "angular_step_rad", c.refinement.angular_step_rad);
  visit("refinement", "refinements", c.refinement.refinements);
  visit("context", "sigma_range_m", c.rbpf.context.noise.sigma_range_m);
  visit("context", "sigma_bearing_rad", c.rbpf.context.noise.sigma_bearing_rad);
  visit("context", "gate_mahalanobis_squared", c.rbpf.context.gate_mahalanobis_squared);
  visit("context", "new_landmark_log_likelihood", c.rbpf.context.new_landmark_log_likelihood);
  visit("keyframes", "distance_m", c.backend.keyframes.distance_m);
  visit("keyframes", "angle_rad", c.backend.keyframes.angle_rad);
  visit("keyframes", "at_context", c.backend.keyframes.at_context);
  visit("graph", "relative_sigma_xy_m", c.backend.relative.sigma_xy_m);
  visit("graph", "relative_sigma_xy_per_m", c.backend.relative.sigma_xy_per_m);
  visit("graph", "relative_sigma_yaw_rad", c.backend.relative.sigma_yaw_rad);
  visit("graph", "relative_sigma_yaw_per_rad", c.backend.relative.sigma_yaw_per_rad);
  visit("graph", "relative_sigma_yaw_per_m", c.backend.relative.sigma_yaw_per_m);
  visit("graph", "odometry_edges", c.backend.odometry_edges);
  visit("graph", "degenerate_match_floor", c.backend.degenerate_match_floor);
  visit("graph", "odometry_sigma_xy_m", c.backend.odometry.sigma_xy_m);
  visit("graph", "odometry_sigma_xy_per_m", c.backend.odometry.sigma_xy_per_m);
  visit("graph", "odometry_sigma_yaw_rad", c.backend.odometry.sigma_yaw_rad);
  visit("graph", "odometry_sigma_yaw_per_m", c.backend.odometry.sigma_yaw_per_m);
  visit("graph", "odometry_sigma_yaw_per_rad", c.backend.odometry.sigma_yaw_per_rad);
  visit("graph", "calibrate_odometry", c.backend.calibrate_odometry);
  visit("graph", "odometry_scale_min", c.backend.odometry_scale_min);
  visit("graph", "odometry_scale_max", c.backend.odometry_scale_max);
  visit("graph", "resolve_every_keyframes", c.backend.resolve_every_keyframes);
  visit("graph", "resolve_iterations", c.backend.resolve_iterations);
  visit("graph", "final_iterations", c.backend.solver.max_iterations);
  visit("graph", "robust_loss", c.robust_loss);
  visit("graph", "robust_scale", c.backend.solver.robust_scale);
  visit("graph", "outlier_chi2_pose", c.backend.outlier_chi2_pose);
  visit("graph", "outlier_chi2_landmark", c.backend.outlier_chi2_landmark);
  visit("graph", "cross_check_translation_m", c.backend.cross_check.max_translation_m);
  visit("graph", "cross_check_rotation_rad", c.backend.cross_check.max_rotation_rad);
  visit("scan_closures", "enabled", c.backend.scan_closures.enabled);
  visit("scan_closures", "submap_keyframes", c.backend.submaps.keyframes);
  visit("scan_closures", "field_sigma_m", c.backend.submaps.field_sigma_m);
  visit("scan_closures", "submap_keyframe_scans_only", c.backend.submaps.keyframe_scans_only);
  visit("scan_closures", "min_travel_m", c.backend.scan_closures.min_travel_m);
  visit("scan_closures", "search_radius_m", c.backend.scan_closures.search_radius_m);
  visit("scan_closures", "keyframe_stride", c.backend.scan_closures.keyframe_stride);
  visit("scan_closures", "max_submaps_per_query", c.backend.scan_closures.max_submaps_per_query);
  visit("scan_closures", "window_m", c.backend.scan_closures.search.window_m);
  visit("scan_closures", "window_rad", c.backend.scan_closures.search.window_rad);
  visit("scan_closures", "linear_step_m", c.backend.scan_closures.search.linear_step_m);
  visit("scan_closures", "angular_step_rad", c.backend.scan_closures.search.angular_step_rad);
  visit("scan_closures", "min_known_fraction", c.backend.scan_closures.search.min_known_fraction);
  visit("scan_closures", "min_score", c.backend.scan_closures.min_score);
  visit("scan_closures", "drift_m_per_m", c.backend.scan_closures.drift_m_per_m);
  visit("scan_closures", "drift_rad_per_m", c.backend.scan_closures.drift_rad_per_m);
  visit("scan_closures", "drift_through_closures", c.backend.scan_closures.drift_through_closures);
  visit("scan_closures", "max_window_m", c.backend.scan_closures.max_window_m);
  visit("scan_closures", "max_window_rad", c.backend.scan_closures.max_window_rad);
  visit("scan_closures", "wide_cells", c.backend.scan_closures.wide_cells);
  visit("scan_closures", "wide_candidates", c.backend.scan_closures.wide_candidates);
  visit("scan_closures", "wide_min_score", c.backend.scan_closures.wide_min_score);
  visit("scan_closures", "wide_keyframe_stride", c.backend.scan_closures.wide_keyframe_stride);
  visit("scan_closures", "widen_after_m", c.backend.scan_closures.widen_after_m);
  visit("scan_closures", "sigma_xy_m", c.backend.scan_closures.sigma_xy_m);
  visit("scan_closures", "sigma_yaw_rad", c.backend.scan_closures.sigma_yaw_rad);
  visit("context_closures", "enabled", c.backend.context_closures);
  visit("context_closures", "gate_mahalanobis_squared", c.backend.context.gate_mahalanobis_squared);
  visit("context_closures", "drift_per_m", c.backend.context.drift_per_m);
  visit("context_closures", "loop_min_distance_m", c.backend.context.loop_min_distance_m);
  visit("context_closures", "detection_floor_m", c.backend.detection_floor_m);
  visit("fused_map", "align_scans", c.fused_map.refinement.enabled);
  visit("fused_map", "rounds", c.fused_map.rounds);
  visit("fused_map", "anchor_to_start", c.fused_map.anchor_to_start);
  visit("fused_map", "field_sigma_m", c.fused_map.refinement.field_sigma_m);
  visit("fused_map", "occupied_log_odds", c.fused_map.refinement.occupied_log_odds);
  visit("fused_map", "translation_weight", c.fused_map.refinement.translation_weight);
  visit("fused_map", "rotation_weight", c.fused_map.refinement.rotation_weight);
  visit("fused_map", "max_iterations", c.fused_map.refinement.max_iterations);
  visit("fused_map", "function_tolerance", c.fused_map.refinement.function_tolerance);
  visit("fused_map", "recovery_below", c.fused_map.refinement.recovery_below);
  visit("fused_map", "recovery_margin", c.fused_map.refinement.recovery_margin);
  visit("fused_map", "recovery_window_m", c.fused_map.refinement.recovery_search.window_m);
  visit("fused_map", "recovery_window_rad", c.fused_map.refinement.recovery_search.window_rad);
  visit("fused_map", "min_beam_spacing_rad", c.fused_map.refinement.min_beam_spacing_rad);
  visit("fused_map", "neighbour_starts", c.fused_map.refinement.neighbour_starts);
  visit("fused_map", "max_shift_m", c.fused_map.refinement.max_shift_m);
  visit("fused_map", "max_turn_rad", c.fused_map.refinement.max_turn_rad);
}

}  // namespace

std::string ValidateSlamConfig(const SlamConfig& c) {
  if (!(c.grid.resolution_m > 0.0)) return "grid.resolution_m must be positive";
  if (!(c.log.laser.max_range_m > c.log.laser.min_range_m)) return "log.max_range_m must exceed log.min_range_m";
  if (!(c.log.reorder_window_s >= 0.0)) return "log.reorder_window_s must not be negative";
  if (!(c.grid.log_odds_hit > 0.0)) return "grid.log_odds_hit must be positive";
  if (!(c.grid.log_odds_miss < 0.0)) return "grid.log_odds_miss must be negative";
  if (!(c.grid.log_odds_min < 0.0 && c.grid.log_odds_max > 0.0))
    return "grid.log_odds_min must be negative and grid.log_odds_max positive";
  if (!(c.insertion.max_usable_range_m > 0.0)) return "insertion.max_usable_range_m must be positive";
  if (!(c.insertion.no_return_clear_range_m >= 0.0)) return "insertion.no_return_clear_range_m must not be negative";
  if (!(c.map_image.free_threshold < c.map_image.occupied_threshold))
    return "map_image.free_threshold must be below map_image.occupied_threshold";
  if (c.map_image.margin_cells < 0) return "map_image.margin_cells must not be negative";
  if (c.rbpf.particles < 1) return "rbpf.particles must be at least 1";
  if (!(c.rbpf.linear_update_m >= 0.0 && c.rbpf.angular_update_rad >= 0.0))
    return "rbpf.linear_update_m and rbpf.angular_update_rad must not be negative";
  if (!(c.rbpf.resample_threshold >= 0.0 && c.rbpf.resample_threshold <= 1.0))
    return "rbpf.resample_threshold must be in [0, 1]";
  if (!(c.rbpf.observation_gain > 0.0)) return "rbpf.observation_gain must be positive";
  if (!(c.rbpf.motion.srr >= 0 && c.rbpf.motion.srt >= 0 && c.rbpf.motion.str >= 0 && c.rbpf.motion.stt >= 0))
    return "motion noise parameters must not be negative";
  if (c.rbpf.matcher.kernel_size < 0 || c.rbpf.matcher.kernel_size > 5) return "matcher.kernel_size must be in 0..5";
  if (!(c.rbpf.matcher.score_sigma > 0.0 && c.rbpf.matcher.likelihood_sigma > 0.0))
    return "matcher.score_sigma and matcher.likelihood_sigma must be positive";
  if (!(c.rbpf.matcher.linear_step_m > 0.0 && c.rbpf.matcher.angular_step_rad > 0.0))
    return "matcher steps must be positive";
  if (!(c.refinement.linear_step_m > 0.0 && c.refinement.angular_step_rad > 0.0))
    return "refinement steps must be positive";
  if (c.rbpf.matcher.refinements < 0 || c.refinement.refinements < 0 || c.rbpf.matcher.min_beam_spacing_rad < 0.0)
    return "matcher.refinements, refinement.refinements and matcher.min_beam_spacing_rad must not be negative";
  if (!(c.rbpf.matcher.linear_odometry_reliability >= 0.0 && c.rbpf.matcher.angular_odometry_reliability >= 0.0 &&
        c.rbpf.tracking_linear_odometry_reliability >= 0.0 && c.refinement.linear_odometry_reliability >= 0.0))
    return "odometry reliabilities must not be negative";
  if (!(c.rbpf.proposal.linear_step_m > 0.0 && c.rbpf.proposal.angular_step_rad > 0.0 &&
        c.rbpf.proposal.linear_range_m >= 0.0 && c.rbpf.proposal.angular_range_rad >= 0.0))
    return "proposal ranges must not be negative and steps must be positive";
  if (!(c.rbpf.context.noise.sigma_range_m > 0.0 && c.rbpf.context.noise.sigma_bearing_rad > 0.0))
    return "context sigmas must be positive";
  if (!(c.rbpf.context.gate_mahalanobis_squared > 0.0)) return "context.gate_mahalanobis_squared must be positive";
  const backend::FusionOptions& b = c.backend;
  if (!(b.keyframes.distance_m > 0.0 && b.keyframes.angle_rad > 0.0))
    return "keyframes.distance_m and keyframes.angle_rad must be positive";
  auto valid_noise = [](const backend::RelativeEdgeNoise& n) {
    return n.sigma_xy_m > 0.0 && n.sigma_yaw_rad > 0.0 && n.sigma_xy_per_m >= 0.0 && n.sigma_yaw_per_rad >= 0.0 &&
           n.sigma_yaw_per_m >= 0.0;
  };
  if (!(b.degenerate_match_floor > 0.0 && b.degenerate_match_floor <= 1.0))
    return "graph.degenerate_match_floor must lie in (0, 1]";
  if (!valid_noise(b.relative))
    return "graph.relative_sigma_* must be positive (the per-metre and per-radian parts may be 0)";
  if (!valid_noise(b.odometry))
    return "graph.odometry_sigma_* must be positive (the per-metre and per-radian parts may be 0)";
  if (!(b.odometry_scale_min > 0.0 && b.odometry_scale_min <= b.odometry_scale_max))
    return "graph.odometry_scale_min must be positive and not above odometry_scale_max";
  if (b.resolve_every_keyframes < 0 || b.resolve_iterations < 0 || b.solver.max_iterations < 0)
    return "graph.resolve_every_keyframes and the iteration counts must not be negative";
  if (c.robust_loss != "none" && c.robust_loss != "huber" && c.robust_loss != "cauchy")
    return "graph.robust_loss must be none, huber or cauchy, not '" + c.robust_loss + "'";
  if (!(b.solver.robust_scale > 0.0 && b.outlier_chi2_pose > 0.0 && b.outlier_chi2_landmark > 0.0))
    return "graph.robust_scale and the outlier thresholds must be positive";
  const backend::ScanLoopClosureOptions& s = b.scan_closures;
  if (b.submaps.keyframes < 1 || s.keyframe_stride < 1 || s.max_submaps_per_query < 0)
    return "scan_closures.submap_keyframes and keyframe_stride must be at least 1, max_submaps_per_query not negative";
  if (!(b.submaps.field_sigma_m > 0.0 && s.search.linear_step_m > 0.0 && s.search.angular_step_rad > 0.0 &&
        s.sigma_xy_m > 0.0 && s.sigma_yaw_rad > 0.0))
    return "scan_closures sigmas and steps must be positive";
  if (!(s.search.window_m >= 0.0 && s.search.window_rad >= 0.0 && s.min_travel_m >= 0.0 && s.search_radius_m >= 0.0))
    return "scan_closures windows, travel and radius must not be negative";
  if (!(s.search.min_known_fraction > 0.0 && s.search.min_known_fraction <= 1.0))
    return "scan_closures.min_known_fraction must be in (0, 1]";
  if (!(s.drift_m_per_m >= 0.0 && s.drift_rad_per_m >= 0.0 && s.max_window_m >= 0.0 && s.max_window_rad >= 0.0 &&
        s.widen_after_m >= 0.0))
    return "scan_closures drifts, widen_after_m and maximum windows must not be negative";
  if (s.wide_cells < 1 || s.wide_candidates < 1 || s.wide_keyframe_stride < 1)
    return "scan_closures.wide_cells, wide_candidates and wide_keyframe_stride must be at least 1";
  if (!(b.context.gate_mahalanobis_squared > 0.0 && b.context.drift_per_m >= 0.0 &&
        b.context.loop_min_distance_m >= 0.0 && b.detection_floor_m >= 0.0))
    return "context_closures gate must be positive, drift, loop distance and detection floor not negative";
  const backend::FusedMapOptions& m = c.fused_map;
  if (m.rounds < 0 || m.refinement.max_iterations < 0 || m.refinement.neighbour_starts < 0)
    return "fused_map.rounds, max_iterations and neighbour_starts must not be negative";
  const backend::SmoothRefinementOptions& r = m.refinement;
  if (!(r.recovery_below >= 0.0 && r.recovery_below <= 1.0 && r.recovery_margin >= 0.0 &&
        r.recovery_search.window_m >= 0.0 && r.recovery_search.window_rad >= 0.0))
    return "fused_map.recovery_below must lie in [0, 1], recovery_margin and the recovery windows must not be negative";
  if (!(m.refinement.field_sigma_m > 0.0 && m.refinement.function_tolerance > 0.0 &&
        m.refinement.translation_weight >= 0.0 && m.refinement.rotation_weight >= 0.0 &&
        m.refinement.max_shift_m >= 0.0 && m.refinement.max_turn_rad >= 0.0))
    return "fused_map.field_sigma_m and function_tolerance must be positive, its weights and limits not negative";
  return "";
}

backend::RobustLoss RobustLossNamed(const std::string& name) {
  if (name == "none") return backend::RobustLoss::kNone;
  if (name == "huber") return backend::RobustLoss::kHuber;
  return backend::RobustLoss::kCauchy;
}

frontend::Result<SlamConfig> LoadSlamConfig(const std::string& path, const SlamConfig& defaults) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return frontend::InputError{path, 0, "cannot open configuration file"};
  } catch (const YAML::Exception& e) {
    return frontend::InputError{path, static_cast<std::size_t>(e.mark.line + 1), "not valid YAML: " + e.msg};
  }
  SlamConfig config = defaults;
  if (root.IsNull()) return config;
  if (!root.IsMap()) return frontend::InputError{path, 1, "configuration must be a map of sections"};

  std::map<std::string, std::map<std::string, bool>> known;  // section -> key -> seen
  VisitFields(config, [&](const char* section, const char* key, auto&) { known[section][key] = false; });
  for (const auto& section : root) {
    const std::string name = section.first.as<std::string>();
    if (!known.count(name)) {
      return frontend::InputError{path, static_cast<std::size_t>(section.first.Mark().line + 1),
                                  "unknown configuration section '" + name + "'"};
    }
    if (!section.second.IsMap()) {
      return frontend::InputError{path, static_cast<std::size_t>(section.first.Mark().line + 1),
                                  "section '" + name + "' must be a map of keys"};
    }
    for (const auto& entry : section.second) {
      const std::string key = entry.first.as<std::string>();
      if (!known[name].count(key)) {
        return frontend::InputError{path, static_cast<std::size_t>(entry.first.Mark().line + 1),
                                    "unknown configuration key '" + name + "." + key + "'"};
      }
    }
  }
  std::optional<frontend::InputError> error;
  VisitFields(config, [&](const char* section, const char* key, auto& field) {
    if (error) return;
    // Const lookups: yaml-cpp's non-const operator[] inserts missing keys.
    const YAML::Node& const_root = root;
    const YAML::Node section_node = const_root[section];
    if (!section_node) return;
    const YAML::Node node = section_node[key];
    if (!node) return;
    try {
      field = node.template as<std::decay_t<decltype(field)>>();
    } catch (const YAML::Exception&) {
      error = frontend::InputError{path, static_cast<std::size_t>(node.Mark().line + 1),
                                   "configuration key '" + std::string(section) + "." + key +
                                       "' has a value of the wrong type: '" + node.as<std::string>("?") + "'"};
    }
  });
  if (error) return *error;
  if (const std::string invalid = ValidateSlamConfig(config); !invalid.empty()) {
    return frontend::InputError{path, 0, invalid};
  }
  return config;
}

std::string SlamConfigToYaml(const SlamConfig& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  std::string open_section;
  VisitFields(config, [&](const char* section, const char* key, const auto& field) {
    if (open_section != section) {
      if (!open_section.empty()) out << YAML::EndMap;
      out << YAML::Key << section << YAML::Value << YAML::BeginMap;
      open_section = section;
    }
    out << YAML::Key << key << YAML::Value << field;
  });
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

nlohmann::json SlamConfigToJson(const SlamConfig& config) {
  nlohmann::json json = nlohmann::json::object();
  VisitFields(config, [&](const char* section, const char* key, const auto& field) { json[section][key] = field; });
  return json;
}

}  // namespace contextslam::pipeline
