#include "search/grid_raster.h"

#include <cmath>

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
  return raster;
}

}  // namespace contextslam::search
