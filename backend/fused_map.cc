#include "backend/fused_map.h"

#include <algorithm>
#include <atomic>
#include <optional>

#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include "backend/fusion.h"

namespace contextslam::backend {
namespace {

// The scans of the frames 'which' (every frame when null) inserted at their poses of 'trajectory'.
mapping::OccupancyGrid InsertFrames(const std::vector<frontend::SensorFrame>& frames,
                                    const std::vector<frontend::StampedPose>& trajectory,
                                    const std::vector<std::size_t>* which,
                                    const mapping::OccupancyGridOptions& grid_options,
                                    const mapping::ScanInsertionOptions& insertion_options) {
  mapping::OccupancyGrid grid(grid_options);
  const std::size_t count = std::min(frames.size(), trajectory.size());
  const std::size_t jobs = which != nullptr ? which->size() : count;
  for (std::size_t j = 0; j < jobs; ++j) {
    const std::size_t i = which != nullptr ? (*which)[j] : j;
    if (i < count) mapping::InsertScan(trajectory[i].pose, frames[i].scan, insertion_options, &grid);
  }
  return grid;
}

// Aligns the frames 'which' (every frame when null) with 'aligner' and inserts their scans, in
// that order, at the aligned poses (or the old ones where the alignment failed): the insertion,
// which must keep the order, runs beside the alignments of the frames after it. Returns the
// grid; the aligned poses replace those of 'trajectory', and 'aligned' counts them. With 'start'
// (and 'which' null), every pose is then moved rigidly so that frame 0's aligned pose becomes
// 'start' (not when frame 0 could not be aligned): the grid is drawn moved, and 'anchor' tells
// the motion.
mapping::OccupancyGrid AlignAndInsert(const std::vector<frontend::SensorFrame>& frames,
                                      const std::vector<std::size_t>* which, const ScanAligner& aligner,
                                      const mapping::OccupancyGridOptions& grid_options,
                                      const mapping::ScanInsertionOptions& insertion_options, int threads,
                                      const frontend::Pose2* start, std::vector<frontend::StampedPose>* trajectory,
                                      std::size_t* aligned, FusedMapReport* anchor) {
  mapping::OccupancyGrid grid(grid_options);
  const std::size_t frame_count = std::min(frames.size(), trajectory->size());
  const std::size_t count = which != nullptr ? which->size() : frame_count;  // jobs
  auto frame_of = [&](std::size_t j) { return which != nullptr ? (*which)[j] : j; };
  const std::vector<frontend::StampedPose> input(trajectory->begin(), trajectory->begin() + frame_count);
  constexpr std::size_t kChunk = 32;  // frames per pipeline token
  std::size_t next = 0;
  std::atomic<std::size_t> moved{0};
  bool first_aligned = false;  // frame 0's, set by its alignment before its insertion reads it
  frontend::Pose2 moved_by;    // identity until frame 0 sets it
  const bool anchoring = start != nullptr && which == nullptr && frame_count > 0;
  tbb::task_arena arena(std::max(1, threads));
  arena.execute([&] {
    tbb::parallel_pipeline(
        static_cast<std::size_t>(4 * std::max(1, threads)),
        tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                            [&](tbb::flow_control& control) -> std::size_t {
                                              if (next >= count) {
                                                control.stop();
                                                return 0;
                                              }
                                              const std::size_t first = next;
                                              next += kChunk;
                                              return first;
                                            }) &
            tbb::make_filter<std::size_t, std::size_t>(
                tbb::filter_mode::parallel,
                [&](std::size_t first) {
                  for (std::size_t j = first; j < std::min(first + kChunk, count); ++j) {
                    const std::size_t f = frame_of(j);
                    if (f >= frame_count) continue;
                    if (const std::optional<frontend::Pose2> pose = aligner.Align(frames, input, f)) {
                      (*trajectory)[f].pose = *pose;
                      if (f == 0) first_aligned = true;
                      ++moved;
                    }
                  }
                  return first;
                }) &
            tbb::make_filter<std::size_t, void>(tbb::filter_mode::serial_in_order, [&](std::size_t first) {
              for (std::size_t j = first; j < std::min(first + kChunk, count); ++j) {
                const std::size_t f = frame_of(j);
                if (f >= frame_count) continue;
                if (anchoring && f == 0 && first_aligned) {
                  moved_by = start->Compose((*trajectory)[0].pose.Inverse());
                  anchor->anchored = true;
                  anchor->moved_by = moved_by;
                }
                frontend::Pose2& pose = (*trajectory)[f].pose;
                pose = moved_by.Compose(pose);
                mapping::InsertScan(pose, frames[f].scan, insertion_options, &grid);
              }
            }));
  });
  *aligned = moved;
  return grid;
}

}  // namespace

mapping::MappingResult BuildFusedMap(const std::vector<frontend::SensorFrame>& frames,
                                     std::vector<frontend::StampedPose> trajectory,
                                     const std::vector<std::size_t>& keyframe_frames,
                                     const mapping::OccupancyGridOptions& grid_options,
                                     const mapping::ScanInsertionOptions& insertion_options,
                                     const mapping::ScanMatcherOptions& beams, const FusedMapOptions& options,
                                     const frontend::Pose2& start, FusedMapReport* report) {
  *report = FusedMapReport{};
  std::size_t refined = 0;
  const bool refine = options.refinement.enabled && options.rounds > 0;
  mapping::OccupancyGrid target =
      refine ? InsertFrames(frames, trajectory, &keyframe_frames, grid_options, insertion_options)
             : mapping::OccupancyGrid(grid_options);
  for (int round = 0; refine && round < options.rounds; ++round) {
    const ScanAligner aligner(target, beams, options.refinement);
    if (!aligner.usable()) break;
    target = mapping::OccupancyGrid(grid_options);  // the aligner holds its field: free the grid before the next
    if (round + 1 == options.rounds) {
      mapping::MappingResult result{
          AlignAndInsert(frames, nullptr, aligner, grid_options, insertion_options, options.refinement.threads,
                         options.anchor_to_start ? &start : nullptr, &trajectory, &refined, report),
          {}};
      result.trajectory = std::move(trajectory);
      report->aligned_scans = refined;
      return result;
    }
    // Only the keyframes make the next target, each inserted as soon as it is aligned; the
    // frames between follow them.
    const std::vector<frontend::StampedPose> before = trajectory;
    std::size_t keyframes_aligned = 0;
    target = AlignAndInsert(frames, &keyframe_frames, aligner, grid_options, insertion_options,
                            options.refinement.threads, nullptr, &trajectory, &keyframes_aligned, report);
    std::vector<Se2Vertex> aligned;
    for (std::size_t k = 0; k < keyframe_frames.size(); ++k) {
      const frontend::Pose2& p = trajectory[keyframe_frames[k]].pose;
      aligned.push_back({static_cast<int>(k), p.x_m, p.y_m, p.theta_rad});
    }
    trajectory = InterpolateFromKeyframes(before, keyframe_frames, aligned);
  }
  report->aligned_scans = refined;
  mapping::MappingResult result{InsertFrames(frames, trajectory, nullptr, grid_options, insertion_options), {}};
  result.trajectory = std::move(trajectory);
  return result;
}

bool FusedMapIsLessConsistent(const MapConsistency& filter, const MapConsistency& fused,
                              const FusedMapOptions& options) {
  return fused.mean_misfit_m > options.fallback_misfit_ratio * filter.mean_misfit_m &&
         fused.mean_misfit_m > filter.mean_misfit_m + options.fallback_misfit_margin_m;
}

std::string FusedMapOptions::Validate() const {
  if (std::string invalid = refinement.Validate(); !invalid.empty()) return "refinement." + invalid;
  if (rounds < 0) return "rounds must not be negative";
  if (!(fallback_misfit_ratio > 0.0)) return "fallback_misfit_ratio must be positive";
  if (!(fallback_misfit_margin_m >= 0.0)) return "fallback_misfit_margin_m must not be negative";
  if (std::string invalid = consistency.Validate(); !invalid.empty()) return "consistency." + invalid;
  return "";
}

}  // namespace contextslam::backend
