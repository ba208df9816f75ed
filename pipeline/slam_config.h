#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "backend/fused_map.h"
#include "backend/fusion.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/input_error.h"
#include "mapping/grid_image.h"
#include "mapping/occupancy_grid.h"
#include "mapping/rbpf.h"
#include "mapping/scan_inserter.h"
#include "mapping/scan_refinement.h"
#include "pipeline/run_limits.h"

namespace contextslam::pipeline {

// Leg detection (Section 3.3, frontend/legs/): beams on people's legs get static weights below
// insertion.min_static_weight, so that the filter, its tracking, the backend and the fused map
// neither match nor insert them.
struct LegFilterOptions {
  bool enabled = false;
  std::string model;       // the forest (OpenCV YAML); "" is the shipped one (DefaultLegModelPath)
  double threshold = 0.5;  // leg confidence from which a cluster's beams are dropped
  // Also drop lone one- or two-beam returns, legs too far to classify (LegDetectorOptions).
  bool drop_fragments = true;

  // Empty when valid, else "<field> <reason>".
  std::string Validate() const;
};

// Every tunable of `contextslam map`, grouped by the class that uses it. The defaults are the
// option structs' own (measured in docs/tuning.md); a YAML file given with --config overrides any
// of them. The YAML nests like these members: `backend: {solver: {max_iterations: 100}}` sets
// backend.solver.max_iterations.
struct SlamConfig {
  frontend::CarmenReadOptions log;
  // Mirror odometry increments that move forward while the velocity says the robot backs up
  // (frontend/odometry_repair.h).
  bool mirror_unsigned_reversing = true;
  mapping::OccupancyGridOptions grid;
  mapping::ScanInsertionOptions insertion;
  mapping::GridImageOptions map_image;
  LegFilterOptions legs;
  // The filter's own grid and insertion options are taken from 'grid' and 'insertion' above;
  // seed and threads come from the command line, use_context from the method; the matcher's
  // min_static_weight is insertion.min_static_weight (LoadSlamConfig and Rbpf copy it).
  mapping::RbpfOptions rbpf;
  mapping::ScanRefinementOptions refinement;
  // Place the scans on the filter's final map by the fused map's smooth alignment (fused_map.*),
  // not hill climbing, whose score is piecewise constant below a cell; off: GMapping's placement.
  bool smooth_refinement = true;
  // The backend of --method fused; its context noise is taken from rbpf.context, its threads
  // from the command line.
  backend::FusionOptions backend;
  backend::FusedMapOptions fused_map;
  RunLimits limits;

  // Checks values that no configuration may hold (a zero resolution, a negative window, a number
  // that is not finite, more particles than limits.max_particles ...), by the option structs' own
  // Validate(). Empty when valid, else "<dotted key> <reason>", e.g.
  // "rbpf.matcher.kernel_size must be in 0..5".
  std::string Validate() const;
};

// Reads a YAML configuration over 'defaults'. Unknown sections or keys, a section that is not a
// map, wrong types, unknown enum names (backend.solver.robust_loss: none, huber or cauchy) and
// invalid values (SlamConfig::Validate) are errors naming the file, the line and the full dotted key.
frontend::Result<SlamConfig> LoadSlamConfig(const std::string& path, const SlamConfig& defaults);
// The same on the file's text; 'path' stands for the file in errors.
frontend::Result<SlamConfig> ParseSlamConfig(const std::string& text, const std::string& path,
                                             const SlamConfig& defaults);

// Sets the field at 'key' (a dotted path, as in the YAML: "backend.context_closures") from the
// text of a YAML scalar ("false", "0.3", "cauchy"). Returns the reason when the key is unknown or
// the text is not a value of the field's type; the configuration is not validated here.
std::optional<std::string> SetConfigValue(SlamConfig* config, const std::string& key, const std::string& value);

// The effective configuration as nested YAML (what --print-config prints, and what LoadSlamConfig
// reads), numbers in their shortest form that reads back to the same value.
std::string SlamConfigToYaml(const SlamConfig& config);
// The same, nested the same way, for report.json.
nlohmann::json SlamConfigToJson(const SlamConfig& config);

}  // namespace contextslam::pipeline
