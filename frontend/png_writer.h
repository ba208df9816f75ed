#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace contextslam::frontend {

// The bytes of a PNG file (libpng) of an 8-bit image: 'channels' 1 (grey) or 3 (colour, in
// blue-green-red order when 'bgr', as OpenCV keeps it), rows 'stride' bytes apart, row 0 at the
// top.
std::string EncodePng(const std::uint8_t* pixels, int width, int height, int channels, std::size_t stride, bool bgr);

}  // namespace contextslam::frontend
