#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frontend/input_error.h"
#include "frontend/sensor_frame.h"

namespace contextslam::pipeline {

// Plausibility limits of one mapping run (config `limits.*`): what a run may ask for before it
// is refused, so that one absurd number in a log or a setting is a clear error instead of a run
// that exhausts memory. The defaults are far beyond any real building: FR-Clinic, 430 × 250 m,
// is 43 M cells at 5 cm.
struct RunLimits {
  // The largest map, in cells of the grid's resolution. The map picture is dense: 250 M cells
  // are a 250 MB map.pgm, and about 1 GB of grid in memory.
  double max_map_cells = 2.5e8;
  int max_particles = 10000;
  int max_threads = 256;

  // Empty when valid, else "<field> <reason>".
  std::string Validate() const;
};

// The cells of the smallest grid at 'resolution_m' that holds every robot pose of 'frames'
// (odometry) and 'margin_m' around them: a lower bound of the size of the run's map.
double OdometryMapCells(const std::vector<frontend::SensorFrame>& frames, double resolution_m, double margin_m);

// An error naming 'log' when the map of 'frames' at 'resolution_m' would exceed the limits; the
// run stops before it allocates anything of the map.
std::optional<frontend::InputError> CheckMapSize(const std::string& log,
                                                 const std::vector<frontend::SensorFrame>& frames, double resolution_m,
                                                 double margin_m, const RunLimits& limits);

}  // namespace contextslam::pipeline
