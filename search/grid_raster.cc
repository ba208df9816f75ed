#include "search/grid_raster.h"

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace contextslam::search {

void GridRaster::ToPixel(const Eigen::Vector2d& p, int* row, int* col) const {
  *col = static_cast<int>(std::floor(p.x() / resolution_m)) - origin.x;
  *row = static_cast<int>(std::floor(p.y() / resolution_m)) - origin.y;
}

GridRaster RasterizeGrid(const mapping::OccupancyGrid& grid, const RasterOptions& options) {
  GridRaster raster;
  raster.resolution_m = grid.resolution();
  const mapping::CellBox known = grid.KnownBounds();
  const int margin = options.margin_cells;
  if (known.empty) {
    raster.state = cv::Mat1b(2 * margin, 2 * margin, static_cast<std::uint8_t>(kUnknown));
    raster.origin = {-margin, -margin};
    return raster;
  }
  raster.origin = {known.min.x - margin, known.min.y - margin};
  raster.state =
      cv::Mat1b(known.Height() + 2 * margin, known.Width() + 2 * margin, static_cast<std::uint8_t>(kUnknown));
  for (int y = known.min.y; y <= known.max.y; ++y) {
    std::uint8_t* row = raster.state.ptr<std::uint8_t>(y - raster.origin.y);
    for (int x = known.min.x; x <= known.max.x; ++x) {
      const float log_odds = grid.LogOdds({x, y});
      std::uint8_t& cell = row[x - raster.origin.x];
      if (log_odds > options.occupied_log_odds) {
        cell = kOccupied;
      } else if (log_odds < options.free_log_odds) {
        cell = kFree;
      }
    }
  }
  FillUnseenFloor(&raster, options.free_gap_cells, options.free_hole_max_cells);
  return raster;
}

void FillUnseenFloor(GridRaster* raster, int gap_cells, int hole_max_cells) {
  cv::Mat1b& state = raster->state;
  if (gap_cells > 0) {
    const cv::Mat1b free = state == kFree;
    cv::Mat1b closed;
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * gap_cells + 1, 2 * gap_cells + 1));
    cv::morphologyEx(free, closed, cv::MORPH_CLOSE, kernel);
    state.setTo(static_cast<std::uint8_t>(kFree), closed & (state == kUnknown));
  }
  if (hole_max_cells <= 0) return;
  cv::Mat1i labels;
  const int count = cv::connectedComponents(state == kUnknown, labels, 4, CV_32S);
  // Per unknown component: its size, whether it touches the border (the unseen outside), and
  // how many of its 4-neighbours are free and occupied.
  std::vector<int> size(count, 0), free_border(count, 0), occupied_border(count, 0);
  std::vector<bool> outside(count, false);
  const int rows = state.rows, cols = state.cols;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int label = labels(r, c);
      if (label == 0) continue;
      ++size[label];
      if (r == 0 || c == 0 || r == rows - 1 || c == cols - 1) outside[label] = true;
      for (const auto& [dr, dc] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nr = r + dr, nc = c + dc;
        if (nr < 0 || nc < 0 || nr >= rows || nc >= cols) continue;
        if (state(nr, nc) == kFree) ++free_border[label];
        if (state(nr, nc) == kOccupied) ++occupied_border[label];
      }
    }
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int label = labels(r, c);
      if (label != 0 && !outside[label] && size[label] <= hole_max_cells &&
          free_border[label] >= occupied_border[label]) {
        state(r, c) = kFree;
      }
    }
  }
}

}  // namespace contextslam::search
