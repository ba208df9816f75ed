#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend/branch_and_bound_matcher.h"
#include "backend/likelihood_field.h"
#include "frontend/sensor_frame.h"
#include "frontend/trajectory_io.h"
#include "mapping/hit_cells.h"
#include "mapping/occupancy_grid.h"
#include "mapping/scan_inserter.h"

namespace contextslam::backend {

// The measurements behind these defaults: docs/tuning.md.
struct SubmapOptions {
  // Keyframes per submap; consecutive submaps share their boundary keyframe.
  int keyframes = 20;
  // Kernel of the submaps' likelihood fields (see LikelihoodField).
  double field_sigma_m = 0.05;
  double occupied_log_odds = 0.0;
  // Only the keyframes' scans go into a submap, not every frame between. Off: a submap of every
  // frame is the steadier one; the keyframes alone are faster, and better on some logs only.
  bool keyframe_scans_only = false;
  // Submaps are built independently, in parallel; the result does not depend on this.
  int threads = 1;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// A local occupancy grid of a run of consecutive keyframes, in the frame of its first keyframe
// (the anchor): rigid, so a scan matched against it gives a pose relative to the anchor however
// the graph later moves the anchor.
struct Submap {
  std::size_t first_keyframe = 0;  // positions in the keyframe list, both included
  std::size_t last_keyframe = 0;
  // The submap's grid as its hit and seen cells, all a match and a field read (HitCells::ToGrid
  // gives the grid).
  mapping::HitCells hits;
  // Its likelihood field, of the kernel and wall threshold below: built by FieldOf when a search
  // first needs it, as most submaps are never searched and a long-range laser's fields are
  // large.
  std::optional<LikelihoodField> field;
  double field_sigma_m = SubmapOptions{}.field_sigma_m;
  double occupied_log_odds = SubmapOptions{}.occupied_log_odds;
  // field.MaxPooled, for wide searches: built when the first one needs it.
  LikelihoodField pooled_field;
  // The field's pyramid, for wide searches by branch and bound: built when the first one needs it.
  std::shared_ptr<const FieldPyramid> pyramid;
};

// The submap's likelihood field, built from its cells the first time (not thread-safe then:
// build the fields a parallel search reads before it starts).
const LikelihoodField& FieldOf(Submap& submap);

// Submaps over 'keyframes' (frame indices, increasing): the keyframes from a submap's first to
// its last (or every frame between them, when not keyframe_scans_only) inserted at their poses
// in 'trajectory' relative to the anchor's.
std::vector<Submap> BuildSubmaps(const std::vector<frontend::SensorFrame>& frames,
                                 const std::vector<frontend::StampedPose>& trajectory,
                                 const std::vector<std::size_t>& keyframes, const SubmapOptions& options,
                                 const mapping::OccupancyGridOptions& grid_options,
                                 const mapping::ScanInsertionOptions& insertion_options);

}  // namespace contextslam::backend
