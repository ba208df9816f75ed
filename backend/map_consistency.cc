#include "backend/map_consistency.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

namespace contextslam::backend {
namespace {

// A beam as InsertScan traces it: from the laser to where it stops clearing, and whether it
// ends on an obstacle.
struct TracedBeam {
  Eigen::Vector2d from;
  Eigen::Vector2d to;
  bool obstacle = false;
};

template <typename Visit>
void ForEachBeam(const std::vector<frontend::SensorFrame>& frames, const std::vector<frontend::StampedPose>& trajectory,
                 const mapping::ScanInsertionOptions& insertion, const MapConsistencyOptions& options, Visit&& visit) {
  const std::size_t scan_stride = static_cast<std::size_t>(options.scan_stride);
  const std::size_t beam_stride = static_cast<std::size_t>(options.beam_stride);
  for (std::size_t f = 0; f < frames.size() && f < trajectory.size(); f += scan_stride) {
    const frontend::LaserScan& scan = frames[f].scan;
    const frontend::Pose2 laser = trajectory[f].pose.Compose(scan.laser_offset);
    for (std::size_t i = 0; i < scan.size(); i += beam_stride) {
      if (!scan.IsValid(i) || scan.StaticWeight(i) < insertion.min_static_weight) continue;
      const bool no_return = scan.IsNoReturn(i);
      const double range = scan.ranges_m[i];
      TracedBeam beam;
      beam.obstacle = !no_return && range <= insertion.max_usable_range_m;
      const double length =
          no_return ? insertion.no_return_clear_range_m : std::min(range, insertion.max_usable_range_m);
      const double angle = laser.theta_rad + scan.BeamAngle(i);
      beam.from = laser.Translation();
      beam.to = beam.from + length * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      visit(f, beam);
    }
  }
}

// Per cell, a bit for each block whose beams ended on it as an obstacle, and one for each block
// that observed it at all (passed through or ended in it).
class BlockMasks {
 public:
  BlockMasks(const mapping::CellIndex& min, const mapping::CellIndex& max)
      : min_(min),
        width_(max.x - min.x + 1),
        height_(max.y - min.y + 1),
        hit_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0),
        seen_(hit_.size(), 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t Index(const mapping::CellIndex& cell) const {
    return static_cast<std::size_t>(cell.y - min_.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(cell.x - min_.x);
  }
  void MarkHit(std::size_t index, std::uint8_t bit) { hit_[index] |= bit; }
  void MarkSeen(std::size_t index, std::uint8_t bit) { seen_[index] |= bit; }
  std::uint8_t hit(std::size_t index) const { return hit_[index]; }
  std::uint8_t seen(std::size_t index) const { return seen_[index]; }

 private:
  mapping::CellIndex min_;
  int width_;
  int height_;
  std::vector<std::uint8_t> hit_;
  std::vector<std::uint8_t> seen_;
};

struct Endpoint {
  std::size_t cell;
  int block;
};

// Distance (cells) from every cell to the nearest wall 'block' saw.
cv::Mat DistanceToWallsOf(const BlockMasks& masks, int block) {
  const auto bit = static_cast<std::uint8_t>(1u << block);
  cv::Mat free_of_walls(masks.height(), masks.width(), CV_8U);
  // The masks are row-major over the box, as the image is.
  auto* pixel = free_of_walls.ptr<std::uint8_t>();
  for (std::size_t i = 0; i < free_of_walls.total(); ++i) pixel[i] = (masks.hit(i) & bit) ? 0 : 255;
  cv::Mat distance;
  cv::distanceTransform(free_of_walls, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return distance;
}

}  // namespace

MapConsistency MeasureMapConsistency(const std::vector<frontend::SensorFrame>& frames,
                                     const std::vector<frontend::StampedPose>& trajectory,
                                     const mapping::ScanInsertionOptions& insertion,
                                     const MapConsistencyOptions& options) {
  const double resolution = options.resolution_m;
  const auto to_cell = [resolution](const Eigen::Vector2d& p) {
    return mapping::CellIndex{static_cast<int>(std::floor(p.x() / resolution)),
                              static_cast<int>(std::floor(p.y() / resolution))};
  };
  mapping::CellIndex min{std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};
  mapping::CellIndex max{std::numeric_limits<int>::min(), std::numeric_limits<int>::min()};
  ForEachBeam(frames, trajectory, insertion, options, [&](std::size_t, const TracedBeam& beam) {
    for (const Eigen::Vector2d& end : {beam.from, beam.to}) {
      const mapping::CellIndex cell = to_cell(end);
      min = {std::min(min.x, cell.x), std::min(min.y, cell.y)};
      max = {std::max(max.x, cell.x), std::max(max.y, cell.y)};
    }
  });
  if (min.x > max.x) return {};
  BlockMasks masks(min, max);
  const std::size_t frame_count = std::min(frames.size(), trajectory.size());
  const auto block_of = [&](std::size_t frame) {
    return static_cast<int>(frame * static_cast<std::size_t>(options.blocks) / frame_count);
  };
  std::vector<Endpoint> endpoints;
  ForEachBeam(frames, trajectory, insertion, options, [&](std::size_t frame, const TracedBeam& beam) {
    const int block = block_of(frame);
    const auto bit = static_cast<std::uint8_t>(1u << block);
    const mapping::CellIndex end = to_cell(beam.to);
    mapping::TraceLine(to_cell(beam.from), end,
                       [&](const mapping::CellIndex& cell) { masks.MarkSeen(masks.Index(cell), bit); });
    if (!beam.obstacle) return;
    masks.MarkHit(masks.Index(end), bit);
    endpoints.push_back({masks.Index(end), block});
  });

  // Each endpoint against each other block that saw its cell: the nearest of all the other
  // blocks' walls would be those of its own pass, moved with it.
  double misfit = 0.0;
  MapConsistency result;
  const double max_misfit_cells = options.max_misfit_m / resolution;
  for (int other = 0; other < options.blocks; ++other) {
    const cv::Mat distance = DistanceToWallsOf(masks, other);
    const auto bit = static_cast<std::uint8_t>(1u << other);
    for (const Endpoint& endpoint : endpoints) {
      if (endpoint.block == other || !(masks.seen(endpoint.cell) & bit)) continue;
      misfit += std::min(static_cast<double>(distance.ptr<float>()[endpoint.cell]), max_misfit_cells);
      ++result.comparisons;
    }
  }
  if (result.comparisons > 0) result.mean_misfit_m = misfit * resolution / static_cast<double>(result.comparisons);
  return result;
}

std::string MapConsistencyOptions::Validate() const {
  if (!(resolution_m > 0.0)) return "resolution_m must be positive";
  if (blocks < 2 || blocks > 8) return "blocks must be in 2..8";
  if (scan_stride < 1) return "scan_stride must be at least 1";
  if (beam_stride < 1) return "beam_stride must be at least 1";
  if (!(max_misfit_m > 0.0)) return "max_misfit_m must be positive";
  return "";
}

}  // namespace contextslam::backend
