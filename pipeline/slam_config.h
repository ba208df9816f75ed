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
#include "mapping/scan_inserter.h"
#include "mapping/scan_refinement.h"

namespace contextslam::pipeline {

// Every tunable of `contextslam map`, grouped by the class that uses it. The defaults are the
// option structs' own (measured in docs/tuning.md); a YAML file given with --config overrides any
// of them.
struct SlamConfig {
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
  // Place the scans on the filter's final map by the fused map's smooth alignment (fused_map.*),
  // not hill climbing, whose score is piecewise constant below a cell; off: GMapping's placement.
  bool smooth_refinement = true;
  // The backend of --method fused; its context noise is taken from rbpf.context.
  backend::FusionOptions backend;
  backend::FusedMapOptions fused_map;
  std::string robust_loss = "cauchy";  // backend.solver.robust_loss: none, huber or cauchy
};

// backend::RobustLoss of a robust_loss name ('cauchy' for a name ValidateSlamConfig rejects).
backend::RobustLoss RobustLossNamed(const std::string& name);

// Reads a YAML configuration over 'defaults'. Unknown sections or keys, wrong types and
// out-of-range values are errors naming the file, line and key.
frontend::Result<SlamConfig> LoadSlamConfig(const std::string& path, const SlamConfig& defaults);

// Checks values that no configuration may hold (a zero resolution, a negative window ...).
// Returns an empty string when 'config' is valid, else the reason.
std::string ValidateSlamConfig(const SlamConfig& config);

// The effective configuration as YAML (what --print-config prints, and what LoadSlamConfig reads).
std::string SlamConfigToYaml(const SlamConfig& config);
nlohmann::json SlamConfigToJson(const SlamConfig& config);

}  // namespace contextslam::pipeline
