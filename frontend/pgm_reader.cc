#include "frontend/pgm_reader.h"

#include <cctype>
#include <charconv>

#include "frontend/file_io.h"

namespace contextslam::frontend {
namespace {

// Reads the next header number, skipping white space and '#' comments; -1 when there is none.
long NextNumber(const std::string& data, std::size_t& at) {
  for (;;) {
    while (at < data.size() && std::isspace(static_cast<unsigned char>(data[at]))) ++at;
    if (at < data.size() && data[at] == '#') {
      while (at < data.size() && data[at] != '\n') ++at;
      continue;
    }
    break;
  }
  long value = -1;
  const auto [end, ec] = std::from_chars(data.data() + at, data.data() + data.size(), value);
  if (ec != std::errc()) return -1;
  at = static_cast<std::size_t>(end - data.data());
  return value;
}

}  // namespace

Result<GreyImage> ReadPgm(const std::string& path) {
  auto content = ReadWholeFile(path);
  if (!content) return content.error();
  return ParsePgm(content.value(), path);
}

Result<GreyImage> ParsePgm(const std::string& data, const std::string& path) {
  if (data.size() < 2 || data[0] != 'P' || (data[1] != '5' && data[1] != '2')) {
    return InputError{path, 0, "not a PGM image (P5 or P2)"};
  }
  const bool binary = data[1] == '5';
  std::size_t at = 2;
  const long width = NextNumber(data, at);
  const long height = NextNumber(data, at);
  const long max_value = NextNumber(data, at);
  if (width <= 0 || height <= 0 || width > 100000 || height > 100000 || max_value <= 0 || max_value > 65535) {
    return InputError{path, 0, "PGM header needs a positive width, height and maximum value"};
  }
  GreyImage image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const bool wide = max_value > 255;
  // Checked before allocating: a header may claim more pixels than the file holds. A binary pixel
  // is one or two bytes, a text one at least two characters (a digit and a separator).
  const std::size_t least_bytes = binary ? count * (wide ? 2 : 1) : 2 * count - 1;
  if (data.size() - std::min(data.size(), at) < least_bytes) {
    return InputError{path, 0,
                      "PGM header claims " + std::to_string(width) + "x" + std::to_string(height) +
                          " pixels, more than the file holds"};
  }
  image.pixels.resize(count);
  auto scale = [&](long v) { return static_cast<std::uint8_t>(v * 255 / max_value); };
  if (binary) {
    ++at;  // the single white-space byte after the maximum value
    const std::size_t bytes = count * (wide ? 2 : 1);
    if (data.size() < at + bytes) return InputError{path, 0, "PGM pixel data is truncated"};
    for (std::size_t i = 0; i < count; ++i) {
      const long v =
          wide ? (static_cast<unsigned char>(data[at + 2 * i]) << 8) | static_cast<unsigned char>(data[at + 2 * i + 1])
               : static_cast<unsigned char>(data[at + i]);
      image.pixels[i] = scale(v);
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      const long v = NextNumber(data, at);
      if (v < 0 || v > max_value) return InputError{path, 0, "PGM pixel data is truncated or out of range"};
      image.pixels[i] = scale(v);
    }
  }
  return image;
}

}  // namespace contextslam::frontend
