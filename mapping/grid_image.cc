#include "mapping/grid_image.h"

#include <cstdio>

namespace contextslam::mapping {

GridImage RenderGridImage(const OccupancyGrid& grid, const GridImageOptions& options) {
  GridImage image;
  image.resolution_m = grid.resolution();
  CellBox box = grid.KnownBounds();
  if (box.empty) box = {CellIndex{0, 0}, CellIndex{0, 0}, false};
  box.min.x -= options.margin_cells;
  box.min.y -= options.margin_cells;
  box.max.x += options.margin_cells;
  box.max.y += options.margin_cells;
  image.width = box.Width();
  image.height = box.Height();
  image.origin_cell = box.min;
  image.origin_m = {box.min.x * grid.resolution(), box.min.y * grid.resolution()};
  image.pixels.assign(static_cast<std::size_t>(image.width) * image.height, GridImage::kUnknown);
  for (int row = 0; row < image.height; ++row) {
    const int y = box.max.y - row;
    for (int column = 0; column < image.width; ++column) {
      const CellIndex cell{box.min.x + column, y};
      if (!grid.IsKnown(cell)) continue;
      const double p = grid.Probability(cell);
      std::uint8_t& pixel = image.pixels[static_cast<std::size_t>(row) * image.width + column];
      if (p > options.occupied_threshold) {
        pixel = GridImage::kOccupied;
      } else if (p < options.free_threshold) {
        pixel = GridImage::kFree;
      }
    }
  }
  return image;
}

std::string FormatPgm(const GridImage& image) {
  std::string out = "P5\n# contextslam occupancy map\n" + std::to_string(image.width) + " " +
                    std::to_string(image.height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(image.pixels.data()), image.pixels.size());
  return out;
}

std::string FormatMapYaml(const GridImage& image, const std::string& image_file, const GridImageOptions& options) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "image: %s\nresolution: %.6g\norigin: [%.6f, %.6f, 0.0]\nnegate: 0\n"
                "occupied_thresh: %.6g\nfree_thresh: %.6g\n",
                image_file.c_str(), image.resolution_m, image.origin_m.x(), image.origin_m.y(),
                options.occupied_threshold, options.free_threshold);
  return buffer;
}

std::string GridImageOptions::Validate() const {
  if (!(free_threshold < occupied_threshold)) return "free_threshold must be below occupied_threshold";
  if (margin_cells < 0 || margin_cells > 10000) return "margin_cells must be in 0..10000";
  return "";
}

}  // namespace contextslam::mapping
