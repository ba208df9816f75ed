#include "pipeline/slam_config.h"

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "frontend/file_io.h"

namespace contextslam::pipeline {
namespace {

// Calls visit(path, field) for every configuration field, 'path' the dotted path of the field in
// SlamConfig (and so its key in the nested YAML): the single list from which loading, printing and
// the report are all made. Fields of one section are listed together. Not listed: what the session
// sets itself (rbpf.use_context, seed, threads, grid, insertion; backend.context_noise, threads;
// the refinements' threads; the matcher's min_static_weight, which is insertion's).
// The fields of the log, the odometry repair, the grid, its insertion and its picture.
template <typename Config, typename Visitor>
void VisitInputFields(Config& c, Visitor& visit) {
  visit("log.laser.max_range_m", c.log.laser.max_range_m);
  visit("log.laser.min_range_m", c.log.laser.min_range_m);
  visit("log.reorder_window_s", c.log.reorder_window_s);
  visit("log.max_odometry_jump_m", c.log.max_odometry_jump_m);
  visit("log.file_order", c.log.file_order);
  visit("log.strict", c.log.strict);
  visit("log.skip_bad_lines", c.log.skip_bad_lines);
  visit("mirror_unsigned_reversing", c.mirror_unsigned_reversing);
  visit("grid.resolution_m", c.grid.resolution_m);
  visit("grid.log_odds_hit", c.grid.log_odds_hit);
  visit("grid.log_odds_miss", c.grid.log_odds_miss);
  visit("grid.log_odds_min", c.grid.log_odds_min);
  visit("grid.log_odds_max", c.grid.log_odds_max);
  visit("insertion.max_usable_range_m", c.insertion.max_usable_range_m);
  visit("insertion.no_return_clear_range_m", c.insertion.no_return_clear_range_m);
  visit("insertion.min_static_weight", c.insertion.min_static_weight);
  visit("legs.enabled", c.legs.enabled);
  visit("legs.model", c.legs.model);
  visit("legs.threshold", c.legs.threshold);
  visit("legs.drop_fragments", c.legs.drop_fragments);
  visit("map_image.occupied_threshold", c.map_image.occupied_threshold);
  visit("map_image.free_threshold", c.map_image.free_threshold);
  visit("map_image.margin_cells", c.map_image.margin_cells);
}

// The fields of the particle filter and the final placement of its scans.
template <typename Config, typename Visitor>
void VisitFilterFields(Config& c, Visitor& visit) {
  visit("rbpf.particles", c.rbpf.particles);
  visit("rbpf.linear_update_m", c.rbpf.linear_update_m);
  visit("rbpf.angular_update_rad", c.rbpf.angular_update_rad);
  visit("rbpf.resample_threshold", c.rbpf.resample_threshold);
  visit("rbpf.observation_gain", c.rbpf.observation_gain);
  visit("rbpf.match_between_updates", c.rbpf.match_between_updates);
  visit("rbpf.max_match_shift_m", c.rbpf.max_match_shift_m);
  visit("rbpf.max_match_turn_rad", c.rbpf.max_match_turn_rad);
  visit("rbpf.small_match_shift_m", c.rbpf.small_match_shift_m);
  visit("rbpf.small_match_turn_rad", c.rbpf.small_match_turn_rad);
  visit("rbpf.large_match_score_gain", c.rbpf.large_match_score_gain);
  visit("rbpf.tracking_linear_odometry_reliability", c.rbpf.tracking_linear_odometry_reliability);
  visit("rbpf.motion.srr", c.rbpf.motion.srr);
  visit("rbpf.motion.srt", c.rbpf.motion.srt);
  visit("rbpf.motion.str", c.rbpf.motion.str);
  visit("rbpf.motion.stt", c.rbpf.motion.stt);
  visit("rbpf.matcher.kernel_size", c.rbpf.matcher.kernel_size);
  visit("rbpf.matcher.score_sigma", c.rbpf.matcher.score_sigma);
  visit("rbpf.matcher.likelihood_sigma", c.rbpf.matcher.likelihood_sigma);
  visit("rbpf.matcher.null_likelihood", c.rbpf.matcher.null_likelihood);
  visit("rbpf.matcher.occupied_log_odds", c.rbpf.matcher.occupied_log_odds);
  visit("rbpf.matcher.linear_step_m", c.rbpf.matcher.linear_step_m);
  visit("rbpf.matcher.angular_step_rad", c.rbpf.matcher.angular_step_rad);
  visit("rbpf.matcher.refinements", c.rbpf.matcher.refinements);
  visit("rbpf.matcher.linear_odometry_reliability", c.rbpf.matcher.linear_odometry_reliability);
  visit("rbpf.matcher.angular_odometry_reliability", c.rbpf.matcher.angular_odometry_reliability);
  visit("rbpf.matcher.min_score", c.rbpf.matcher.min_score);
  visit("rbpf.matcher.min_beam_spacing_rad", c.rbpf.matcher.min_beam_spacing_rad);
  visit("rbpf.matcher.min_surface_spread", c.rbpf.matcher.min_surface_spread);
  visit("rbpf.matcher.max_range_m", c.rbpf.matcher.max_range_m);
  visit("rbpf.proposal.linear_range_m", c.rbpf.proposal.linear_range_m);
  visit("rbpf.proposal.linear_step_m", c.rbpf.proposal.linear_step_m);
  visit("rbpf.proposal.angular_range_rad", c.rbpf.proposal.angular_range_rad);
  visit("rbpf.proposal.angular_step_rad", c.rbpf.proposal.angular_step_rad);
  visit("rbpf.context.noise.sigma_range_m", c.rbpf.context.noise.sigma_range_m);
  visit("rbpf.context.noise.sigma_bearing_rad", c.rbpf.context.noise.sigma_bearing_rad);
  visit("rbpf.context.gate_mahalanobis_squared", c.rbpf.context.gate_mahalanobis_squared);
  visit("rbpf.context.new_landmark_log_likelihood", c.rbpf.context.new_landmark_log_likelihood);
  visit("rbpf.context.same_landmark_probability", c.rbpf.context.same_landmark_probability);
  visit("rbpf.context.min_same_text_separation_m", c.rbpf.context.min_same_text_separation_m);
  visit("refinement.enabled", c.refinement.enabled);
  visit("refinement.max_shift_m", c.refinement.max_shift_m);
  visit("refinement.max_turn_rad", c.refinement.max_turn_rad);
  visit("refinement.linear_odometry_reliability", c.refinement.linear_odometry_reliability);
  visit("refinement.linear_step_m", c.refinement.linear_step_m);
  visit("refinement.angular_step_rad", c.refinement.angular_step_rad);
  visit("refinement.refinements", c.refinement.refinements);
  visit("smooth_refinement", c.smooth_refinement);
}

// The fields of the pose-graph backend, offline and online.
template <typename Config, typename Visitor>
void VisitBackendFields(Config& c, Visitor& visit) {
  visit("backend.keyframes.distance_m", c.backend.keyframes.distance_m);
  visit("backend.keyframes.angle_rad", c.backend.keyframes.angle_rad);
  visit("backend.keyframes.at_context", c.backend.keyframes.at_context);
  visit("backend.relative.sigma_xy_m", c.backend.relative.sigma_xy_m);
  visit("backend.relative.sigma_xy_per_m", c.backend.relative.sigma_xy_per_m);
  visit("backend.relative.sigma_yaw_rad", c.backend.relative.sigma_yaw_rad);
  visit("backend.relative.sigma_yaw_per_rad", c.backend.relative.sigma_yaw_per_rad);
  visit("backend.relative.sigma_yaw_per_m", c.backend.relative.sigma_yaw_per_m);
  visit("backend.degenerate_match_floor", c.backend.degenerate_match_floor);
  visit("backend.odometry_edges", c.backend.odometry_edges);
  visit("backend.odometry.sigma_xy_m", c.backend.odometry.sigma_xy_m);
  visit("backend.odometry.sigma_xy_per_m", c.backend.odometry.sigma_xy_per_m);
  visit("backend.odometry.sigma_yaw_rad", c.backend.odometry.sigma_yaw_rad);
  visit("backend.odometry.sigma_yaw_per_rad", c.backend.odometry.sigma_yaw_per_rad);
  visit("backend.odometry.sigma_yaw_per_m", c.backend.odometry.sigma_yaw_per_m);
  visit("backend.calibrate_odometry", c.backend.calibrate_odometry);
  visit("backend.odometry_scale_min", c.backend.odometry_scale_min);
  visit("backend.odometry_scale_max", c.backend.odometry_scale_max);
  visit("backend.submaps.keyframes", c.backend.submaps.keyframes);
  visit("backend.submaps.field_sigma_m", c.backend.submaps.field_sigma_m);
  visit("backend.submaps.occupied_log_odds", c.backend.submaps.occupied_log_odds);
  visit("backend.submaps.keyframe_scans_only", c.backend.submaps.keyframe_scans_only);
  visit("backend.scan_closures.enabled", c.backend.scan_closures.enabled);
  visit("backend.scan_closures.min_travel_m", c.backend.scan_closures.min_travel_m);
  visit("backend.scan_closures.search_radius_m", c.backend.scan_closures.search_radius_m);
  visit("backend.scan_closures.keyframe_stride", c.backend.scan_closures.keyframe_stride);
  visit("backend.scan_closures.max_submaps_per_query", c.backend.scan_closures.max_submaps_per_query);
  visit("backend.scan_closures.max_widened_submaps_per_query", c.backend.scan_closures.max_widened_submaps_per_query);
  visit("backend.scan_closures.search.window_m", c.backend.scan_closures.search.window_m);
  visit("backend.scan_closures.search.window_rad", c.backend.scan_closures.search.window_rad);
  visit("backend.scan_closures.search.linear_step_m", c.backend.scan_closures.search.linear_step_m);
  visit("backend.scan_closures.search.angular_step_rad", c.backend.scan_closures.search.angular_step_rad);
  visit("backend.scan_closures.search.min_known_fraction", c.backend.scan_closures.search.min_known_fraction);
  visit("backend.scan_closures.drift_m_per_m", c.backend.scan_closures.drift_m_per_m);
  visit("backend.scan_closures.drift_rad_per_m", c.backend.scan_closures.drift_rad_per_m);
  visit("backend.scan_closures.drift_through_closures", c.backend.scan_closures.drift_through_closures);
  visit("backend.scan_closures.max_window_m", c.backend.scan_closures.max_window_m);
  visit("backend.scan_closures.max_window_rad", c.backend.scan_closures.max_window_rad);
  visit("backend.scan_closures.wide_cells", c.backend.scan_closures.wide_cells);
  visit("backend.scan_closures.wide_candidates", c.backend.scan_closures.wide_candidates);
  visit("backend.scan_closures.wide_branch_and_bound", c.backend.scan_closures.wide_branch_and_bound);
  visit("backend.scan_closures.wide_pyramid_depth", c.backend.scan_closures.wide_pyramid_depth);
  visit("backend.scan_closures.wide_min_score", c.backend.scan_closures.wide_min_score);
  visit("backend.scan_closures.wide_keyframe_stride", c.backend.scan_closures.wide_keyframe_stride);
  visit("backend.scan_closures.widen_after_m", c.backend.scan_closures.widen_after_m);
  visit("backend.scan_closures.min_score", c.backend.scan_closures.min_score);
  visit("backend.scan_closures.sigma_xy_m", c.backend.scan_closures.sigma_xy_m);
  visit("backend.scan_closures.sigma_yaw_rad", c.backend.scan_closures.sigma_yaw_rad);
  visit("backend.context_closures", c.backend.context_closures);
  visit("backend.context.gate_mahalanobis_squared", c.backend.context.gate_mahalanobis_squared);
  visit("backend.context.drift_per_m", c.backend.context.drift_per_m);
  visit("backend.context.loop_min_distance_m", c.backend.context.loop_min_distance_m);
  visit("backend.context.new_landmark_min_separation_m", c.backend.context.new_landmark_min_separation_m);
  visit("backend.detection_floor_m", c.backend.detection_floor_m);
  visit("backend.resolve_every_keyframes", c.backend.resolve_every_keyframes);
  visit("backend.resolve_iterations", c.backend.resolve_iterations);
  visit("backend.online_resolve_every_keyframes", c.backend.online_resolve_every_keyframes);
  visit("backend.online_odometry_edges", c.backend.online_odometry_edges);
  visit("backend.online_revisit_radius_m", c.backend.online_revisit_radius_m);
  visit("backend.online_revisit_heading_rad", c.backend.online_revisit_heading_rad);
  visit("backend.online_lifelong_window_keyframes", c.backend.online_lifelong_window_keyframes);
  visit("backend.online_lifelong_detections_per_landmark", c.backend.online_lifelong_detections_per_landmark);
  visit("backend.online_lifelong_same_text_separation_m", c.backend.online_lifelong_same_text_separation_m);
  visit("backend.solver.max_iterations", c.backend.solver.max_iterations);
  visit("backend.solver.robust_loss", c.backend.solver.robust_loss);
  visit("backend.solver.robust_scale", c.backend.solver.robust_scale);
  visit("backend.solver.landmark_covariances", c.backend.solver.landmark_covariances);
  visit("backend.outlier_chi2_pose", c.backend.outlier_chi2_pose);
  visit("backend.outlier_chi2_landmark", c.backend.outlier_chi2_landmark);
  visit("backend.cross_check.max_translation_m", c.backend.cross_check.max_translation_m);
  visit("backend.cross_check.max_rotation_rad", c.backend.cross_check.max_rotation_rad);
}

// The fields of the fused map.
template <typename Config, typename Visitor>
void VisitFusedMapFields(Config& c, Visitor& visit) {
  visit("fused_map.refinement.enabled", c.fused_map.refinement.enabled);
  visit("fused_map.refinement.field_sigma_m", c.fused_map.refinement.field_sigma_m);
  visit("fused_map.refinement.occupied_log_odds", c.fused_map.refinement.occupied_log_odds);
  visit("fused_map.refinement.translation_weight", c.fused_map.refinement.translation_weight);
  visit("fused_map.refinement.rotation_weight", c.fused_map.refinement.rotation_weight);
  visit("fused_map.refinement.max_iterations", c.fused_map.refinement.max_iterations);
  visit("fused_map.refinement.function_tolerance", c.fused_map.refinement.function_tolerance);
  visit("fused_map.refinement.min_beam_spacing_rad", c.fused_map.refinement.min_beam_spacing_rad);
  visit("fused_map.refinement.max_shift_m", c.fused_map.refinement.max_shift_m);
  visit("fused_map.refinement.max_turn_rad", c.fused_map.refinement.max_turn_rad);
  visit("fused_map.refinement.neighbour_starts", c.fused_map.refinement.neighbour_starts);
  visit("fused_map.refinement.recovery_below", c.fused_map.refinement.recovery_below);
  visit("fused_map.refinement.recovery_margin", c.fused_map.refinement.recovery_margin);
  visit("fused_map.refinement.recovery_search.window_m", c.fused_map.refinement.recovery_search.window_m);
  visit("fused_map.refinement.recovery_search.window_rad", c.fused_map.refinement.recovery_search.window_rad);
  visit("fused_map.refinement.recovery_search.linear_step_m", c.fused_map.refinement.recovery_search.linear_step_m);
  visit("fused_map.refinement.recovery_search.angular_step_rad",
        c.fused_map.refinement.recovery_search.angular_step_rad);
  visit("fused_map.refinement.recovery_search.min_known_fraction",
        c.fused_map.refinement.recovery_search.min_known_fraction);
  visit("fused_map.rounds", c.fused_map.rounds);
  visit("fused_map.anchor_to_start", c.fused_map.anchor_to_start);
  visit("fused_map.fall_back_to_filter", c.fused_map.fall_back_to_filter);
  visit("fused_map.fallback_misfit_ratio", c.fused_map.fallback_misfit_ratio);
  visit("fused_map.fallback_misfit_margin_m", c.fused_map.fallback_misfit_margin_m);
  visit("fused_map.consistency.resolution_m", c.fused_map.consistency.resolution_m);
  visit("fused_map.consistency.blocks", c.fused_map.consistency.blocks);
  visit("fused_map.consistency.scan_stride", c.fused_map.consistency.scan_stride);
  visit("fused_map.consistency.max_misfit_m", c.fused_map.consistency.max_misfit_m);
  visit("fused_map.consistency.beam_stride", c.fused_map.consistency.beam_stride);
}

// The plausibility limits of a run.
template <typename Config, typename Visitor>
void VisitLimitFields(Config& c, Visitor& visit) {
  visit("limits.max_map_cells", c.limits.max_map_cells);
  visit("limits.max_particles", c.limits.max_particles);
  visit("limits.max_threads", c.limits.max_threads);
}

template <typename Config, typename Visitor>
void VisitFields(Config& c, Visitor&& visit) {
  VisitInputFields(c, visit);
  VisitFilterFields(c, visit);
  VisitBackendFields(c, visit);
  VisitFusedMapFields(c, visit);
  VisitLimitFields(c, visit);
}

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', begin)) {
    parts.push_back(path.substr(begin, dot - begin));
    begin = dot + 1;
  }
  parts.push_back(path.substr(begin));
  return parts;
}

// The shortest text that reads back as 'value' (0.05, not 0.050000000000000003); whole numbers
// keep a ".0" so that they read as reals.
std::string FormatDouble(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string text(buffer, ec == std::errc() ? end : buffer);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string YamlScalar(double value) { return FormatDouble(value); }
std::string YamlScalar(int value) { return std::to_string(value); }
std::string YamlScalar(bool value) { return value ? "true" : "false"; }
// A JSON string is a YAML double-quoted scalar.
std::string YamlScalar(const std::string& value) { return nlohmann::json(value).dump(); }
std::string YamlScalar(backend::RobustLoss value) { return backend::RobustLossName(value); }

nlohmann::json JsonValue(backend::RobustLoss value) { return backend::RobustLossName(value); }
template <typename T>
nlohmann::json JsonValue(const T& value) {
  return value;
}

std::size_t LineOf(const YAML::Node& node) { return static_cast<std::size_t>(node.Mark().line + 1); }

// Reads 'node' into 'field'; the reason when it does not hold a value of the field's type.
std::optional<std::string> ReadValue(const YAML::Node& node, const std::string& path, backend::RobustLoss& field) {
  const std::string name = node.IsScalar() ? node.Scalar() : "?";
  const std::optional<backend::RobustLoss> loss = backend::ParseRobustLoss(name);
  if (!loss) return "configuration key '" + path + "' must be none, huber or cauchy, not '" + name + "'";
  field = *loss;
  return std::nullopt;
}
template <typename T>
std::optional<std::string> ReadValue(const YAML::Node& node, const std::string& path, T& field) {
  if (node.IsScalar()) {
    try {
      field = node.as<T>();
      return std::nullopt;
    } catch (const YAML::Exception&) {
    }
  }
  return "configuration key '" + path + "' has a value of the wrong type: '" +
         (node.IsScalar() ? node.Scalar() : std::string("?")) + "'";
}

// The keys of a configuration file: every field path and every section (a proper prefix of one).
struct KnownPaths {
  std::set<std::string> fields;
  std::set<std::string> sections;
};

KnownPaths KnownConfigPaths() {
  KnownPaths known;
  SlamConfig config;
  VisitFields(config, [&](const std::string& path, auto&) {
    known.fields.insert(path);
    for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', dot + 1)) {
      known.sections.insert(path.substr(0, dot));
    }
  });
  return known;
}

// Whether 'values' holds a key of section 'section'.
bool HasKeyUnder(const std::map<std::string, YAML::Node>& values, const std::string& section) {
  const auto after = values.lower_bound(section + ".");
  return after != values.end() && after->first.compare(0, section.size() + 1, section + ".") == 0;
}

// Collects the value node of every field in 'map' (the section 'prefix', "" for the root) into
// 'values'; an unknown key or section, or a section that is not a map, is an error.
std::optional<frontend::InputError> CollectValues(const std::string& file, const YAML::Node& map,
                                                  const std::string& prefix, const KnownPaths& known,
                                                  std::map<std::string, YAML::Node>* values) {
  for (const auto& entry : map) {
    const std::size_t line = LineOf(entry.first);
    if (!entry.first.IsScalar()) return frontend::InputError{file, line, "configuration keys must be names"};
    const std::string path = prefix.empty() ? entry.first.Scalar() : prefix + "." + entry.first.Scalar();
    if (values->count(path) || (known.sections.count(path) && HasKeyUnder(*values, path))) {
      return frontend::InputError{file, line, "configuration key '" + path + "' is set twice"};
    }
    if (known.fields.count(path)) {
      (*values)[path] = entry.second;
    } else if (known.sections.count(path)) {
      if (!entry.second.IsMap()) {
        return frontend::InputError{file, line, "configuration section '" + path + "' must be a map of keys"};
      }
      if (auto error = CollectValues(file, entry.second, path, known, values)) return error;
    } else {
      return frontend::InputError{
          file, line,
          std::string("unknown configuration ") + (entry.second.IsMap() ? "section" : "key") + " '" + path + "'"};
    }
  }
  return std::nullopt;
}

// The line of the first key that 'reason' ("<dotted key> <reason>") names and the file sets: the
// key itself, or a key of the same section it is compared with; 0 for none.
std::size_t LineOfNamedKey(const std::string& reason, const std::map<std::string, YAML::Node>& values) {
  const std::string key = reason.substr(0, reason.find(' '));
  const std::string section = key.substr(0, key.rfind('.') + 1);  // "" or ending in '.'
  std::size_t begin = 0;
  while (begin < reason.size()) {
    std::size_t end = reason.find(' ', begin);
    if (end == std::string::npos) end = reason.size();
    const std::string word = reason.substr(begin, end - begin);
    for (const std::string& candidate : {word, section + word}) {
      if (const auto value = values.find(candidate); value != values.end()) return LineOf(value->second);
    }
    begin = end + 1;
  }
  return 0;
}

}  // namespace

std::string LegFilterOptions::Validate() const {
  if (!(threshold > 0.0 && threshold <= 1.0)) return "threshold must be in (0, 1]";
  return "";
}

std::string SlamConfig::Validate() const {
  std::string not_finite;
  VisitFields(*this, [&](const std::string& path, const auto& field) {
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, double>) {
      if (not_finite.empty() && !std::isfinite(field)) not_finite = path + " must be a finite number";
    }
  });
  if (!not_finite.empty()) return not_finite;
  if (std::string invalid = limits.Validate(); !invalid.empty()) return "limits." + invalid;
  if (rbpf.particles > limits.max_particles) {
    return "rbpf.particles must be at most limits.max_particles (" + std::to_string(limits.max_particles) + ")";
  }
  if (std::string invalid = log.Validate(); !invalid.empty()) return "log." + invalid;
  if (std::string invalid = grid.Validate(); !invalid.empty()) return "grid." + invalid;
  if (std::string invalid = insertion.Validate(); !invalid.empty()) return "insertion." + invalid;
  if (std::string invalid = map_image.Validate(); !invalid.empty()) return "map_image." + invalid;
  if (std::string invalid = legs.Validate(); !invalid.empty()) return "legs." + invalid;
  // Leg beams get weights below min_static_weight; at 0 nothing is below it.
  if (legs.enabled && !(insertion.min_static_weight > 0.0)) {
    return "legs.enabled needs insertion.min_static_weight above 0 (leg beams are dropped by it)";
  }
  if (std::string invalid = rbpf.Validate(); !invalid.empty()) return "rbpf." + invalid;
  if (std::string invalid = refinement.Validate(); !invalid.empty()) return "refinement." + invalid;
  if (std::string invalid = backend.Validate(); !invalid.empty()) return "backend." + invalid;
  if (std::string invalid = fused_map.Validate(); !invalid.empty()) return "fused_map." + invalid;
  return "";
}

frontend::Result<SlamConfig> LoadSlamConfig(const std::string& path, const SlamConfig& defaults) {
  auto text = frontend::ReadWholeFile(path);
  if (!text) return frontend::InputError{path, 0, "cannot open configuration file: " + text.error().reason};
  return ParseSlamConfig(text.value(), path, defaults);
}

frontend::Result<SlamConfig> ParseSlamConfig(const std::string& text, const std::string& path,
                                             const SlamConfig& defaults) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return frontend::InputError{path, static_cast<std::size_t>(e.mark.line + 1), "not valid YAML: " + e.msg};
  }
  SlamConfig config = defaults;
  if (root.IsNull()) return config;
  if (!root.IsMap()) return frontend::InputError{path, 1, "configuration must be a map of sections"};

  std::map<std::string, YAML::Node> values;  // field path -> its node in the file
  if (auto error = CollectValues(path, root, "", KnownConfigPaths(), &values)) return *error;
  std::optional<frontend::InputError> error;
  VisitFields(config, [&](const std::string& key, auto& field) {
    if (error) return;
    const auto value = values.find(key);
    if (value == values.end()) return;
    if (auto reason = ReadValue(value->second, key, field))
      error = frontend::InputError{path, LineOf(value->second), *reason};
  });
  if (error) return *error;
  config.rbpf.matcher.min_static_weight = config.insertion.min_static_weight;
  if (const std::string invalid = config.Validate(); !invalid.empty()) {
    return frontend::InputError{path, LineOfNamedKey(invalid, values), invalid};
  }
  return config;
}

std::optional<std::string> SetConfigValue(SlamConfig* config, const std::string& key, const std::string& value) {
  bool found = false;
  std::optional<std::string> reason;
  VisitFields(*config, [&](const std::string& path, auto& field) {
    if (path != key) return;
    found = true;
    reason = ReadValue(YAML::Node(value), path, field);
  });
  if (!found) return "unknown configuration key '" + key + "'";
  config->rbpf.matcher.min_static_weight = config->insertion.min_static_weight;
  return reason;
}

std::string SlamConfigToYaml(const SlamConfig& config) {
  std::string yaml;
  std::vector<std::string> open;  // the sections of the previous key
  VisitFields(config, [&](const std::string& path, const auto& field) {
    std::vector<std::string> parts = SplitPath(path);
    const std::string key = parts.back();
    parts.pop_back();
    std::size_t common = 0;
    while (common < open.size() && common < parts.size() && open[common] == parts[common]) ++common;
    open.resize(common);
    for (std::size_t i = common; i < parts.size(); ++i) {
      yaml += std::string(2 * i, ' ') + parts[i] + ":\n";
      open.push_back(parts[i]);
    }
    yaml += std::string(2 * parts.size(), ' ') + key + ": " + YamlScalar(field) + "\n";
  });
  return yaml;
}

nlohmann::json SlamConfigToJson(const SlamConfig& config) {
  nlohmann::json json = nlohmann::json::object();
  VisitFields(config, [&](const std::string& path, const auto& field) {
    std::string pointer = "/" + path;
    for (char& c : pointer) c = c == '.' ? '/' : c;
    json[nlohmann::json::json_pointer(pointer)] = JsonValue(field);
  });
  return json;
}

}  // namespace contextslam::pipeline
