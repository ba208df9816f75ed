#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frontend/input_error.h"

namespace contextslam::frontend {

// An 8-bit grey image, row-major, row 0 at the top.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
  std::uint8_t At(int column, int row) const { return pixels[static_cast<std::size_t>(row) * width + column]; }
};

// Reads a PGM file (binary P5 or plain P2, '#' comments; 16-bit values scaled to 8 bits), as
// map_server maps and world bitmaps are stored.
Result<GreyImage> ReadPgm(const std::string& path);
// The same on the file's bytes; 'path' stands for the file in errors.
Result<GreyImage> ParsePgm(const std::string& data, const std::string& path);

}  // namespace contextslam::frontend
