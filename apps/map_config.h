#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "backend/fused_map.h"
#include "backend/fusion.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/input_error.h"
#include "mapping/grid_image.h"
#include "mapping/occupancy_grid.h"
#include "mapping/rbpf.h"
#include "mapping/scan_refinement.h"
#include "mapping/scan_inserter.h"

namespace contextslam::apps {

// Every tunable of `contextslam map`, grouped by the class that uses it. The defaults are the
// option structs' own; a YAML file given with --config overrides any of them.
struct MapConfig {
  frontend::CarmenReadOptions log;
  // Mirror odometry increments that move forward while the velocity says the robot backs up
  // (frontend/odometry_repair.h).
  bool mirror_unsigned_reversing = true;
  mapping::OccupancyGridOptions grid;
  mapping::ScanInsertionOptions insertion;
  mapping::GridImageOptions map_image;
  // The filter's own grid and insertion options are taken from 'grid' and 'insertion' above;
  // seed and threads come from the command line.
  mapping::RbpfOptions rbpf;
  mapping::ScanRefinementOptions refinement;
  // Place the scans on the filter's final map by the fused map's smooth alignment (its
  // fused_map.* settings: a bicubic likelihood field, Levenberg-Marquardt from each pose)
  // instead of the refinement's hill climbing, whose score is piecewise constant below a cell.
  // Measured against hill climbing, seeds 0-7: Intel 0.022-0.026 m relation error for
  // 0.035-0.038, FR079 0.040-0.042 m for 0.052-0.056; on Intel 2.4 s instead of 5.8 s.
  // Off gives GMapping's scan placement, for studies that want it.
  bool smooth_refinement = true;
  // The backend of --method fused; its context noise is taken from rbpf.context.
  backend::FusionOptions backend;
  backend::FusedMapOptions fused_map;
  std::string robust_loss = "cauchy";  // backend.solver.robust_loss: none, huber or cauchy
};

// backend::RobustLoss of a robust_loss name ('cauchy' for a name ValidateMapConfig rejects).
backend::RobustLoss RobustLossNamed(const std::string& name);

// Reads a YAML configuration over 'defaults'. Unknown sections or keys, wrong types and
// out-of-range values are errors naming the file, line and key.
frontend::Result<MapConfig> LoadMapConfig(const std::string& path, const MapConfig& defaults);

// Checks values that no configuration may hold (a zero resolution, a negative window ...).
// Returns an empty string when 'config' is valid, else the reason.
std::string ValidateMapConfig(const MapConfig& config);

// The effective configuration as YAML (what --print-config prints, and what LoadMapConfig reads).
std::string MapConfigToYaml(const MapConfig& config);
nlohmann::json MapConfigToJson(const MapConfig& config);

}  // namespace contextslam::apps
