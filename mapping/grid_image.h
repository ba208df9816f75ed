#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mapping/occupancy_grid.h"

namespace contextslam::mapping {

// An occupancy grid as the ROS map_server image: 0 occupied, 254 free, 205 unknown.
struct GridImage {
  static constexpr std::uint8_t kOccupied = 0;
  static constexpr std::uint8_t kFree = 254;
  static constexpr std::uint8_t kUnknown = 205;

  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, row 0 at the top (largest y)
  double resolution_m = 0.05;
  // World position of the bottom-left corner of the bottom-left pixel (map_server's origin).
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  // The grid cell shown by the bottom-left pixel.
  CellIndex origin_cell;

  std::uint8_t At(int column, int row) const { return pixels[static_cast<std::size_t>(row) * width + column]; }
  // Pixel (column, row) of world point 'p', possibly outside the image.
  Eigen::Vector2d WorldToPixel(const Eigen::Vector2d& p) const {
    return {(p.x() - origin_m.x()) / resolution_m, height - (p.y() - origin_m.y()) / resolution_m};
  }
};

struct GridImageOptions {
  // map_server's thresholds on occupancy probability.
  double occupied_threshold = 0.65;
  double free_threshold = 0.196;
  // Unknown cells kept around the known part of the map.
  int margin_cells = 10;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// The known part of 'grid' (plus a margin) classified into occupied / free / unknown.
GridImage RenderGridImage(const OccupancyGrid& grid, const GridImageOptions& options);

// Binary PGM (P5) of 'image'.
std::string FormatPgm(const GridImage& image);

// map_server's YAML describing 'image' stored in 'image_file' (a path relative to the YAML).
std::string FormatMapYaml(const GridImage& image, const std::string& image_file, const GridImageOptions& options);

}  // namespace contextslam::mapping
