#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mapping/context_ekf.h"
#include "search/grid_raster.h"

namespace contextslam::search {

// Section 3.5: an aisle is a corridor between parallel shelf walls.
struct AisleOptions {
  double w_min_m = 1.0;  // free width between the walls
  double w_max_m = 2.5;
  double l_min_m = 3.0;  // length of the centre line
  // Occupied or unknown blobs smaller than this inside free space are noise (people, specks)
  // and are treated as free.
  double max_speck_area_m2 = 0.1;
  // Stretches of the centre line this long may lack a wall on one side (a gap in a shelf, a
  // cross passage) and still belong to the aisle.
  double max_wall_gap_m = 0.5;
};

struct Aisle {
  int id = -1;  // stable as the map grows (AisleTracker), in detection order from 0
  // The centre line's ends: the two entrances (one may face a wall: a dead end).
  Eigen::Vector2d entrance_a_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d entrance_b_m = Eigen::Vector2d::Zero();
  double width_m = 0.0;
  double length_m = 0.0;
  std::vector<Eigen::Vector2d> polygon_m;  // the free corridor's outline, grid frame
  // Eq. 20: the context landmarks within w_min / 2 of the aisle (indices into the landmarks
  // given, and their texts).
  std::vector<std::size_t> landmarks;
  std::vector<std::string> texts;
};

// The aisles of one map.
std::vector<Aisle> DetectAisles(const GridRaster& raster, const std::vector<mapping::ContextLandmark>& landmarks,
                                const AisleOptions& options = {});

// Keeps aisle ids stable across detections on a growing map: an aisle that overlaps one found
// before (parallel centre lines, less than half a width apart, overlapping along their length)
// keeps its id (the largest overlaps are matched first); new ones get the next id. An aisle
// missing from one detection and found again later gets its old id back, and one seen in pieces
// for a while keeps its id in the largest piece and gets it back once seen whole.
class AisleTracker {
 public:
  explicit AisleTracker(const AisleOptions& options = {}) : options_(options) {}
  const std::vector<Aisle>& Update(const GridRaster& raster, const std::vector<mapping::ContextLandmark>& landmarks);
  const std::vector<Aisle>& aisles() const { return aisles_; }

 private:
  AisleOptions options_;
  std::vector<Aisle> aisles_;
  // Every aisle ever found, by id: its latest shape, stretched along its line over the longest
  // extent it was seen with.
  std::vector<Aisle> seen_;
  int next_id_ = 0;
};

}  // namespace contextslam::search
