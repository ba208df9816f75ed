// libFuzzer target: the PGM reader (world bitmaps) on any bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "frontend/pgm_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  contextslam::frontend::ParsePgm(std::string(reinterpret_cast<const char*>(data), size), "fuzz.pgm");
  return 0;
}
