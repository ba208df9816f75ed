// libFuzzer target: the CARMEN log reader, strict and lenient, on any bytes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "frontend/carmen_log_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  contextslam::frontend::CarmenReadOptions options;
  contextslam::frontend::ParseCarmenLog(text, "fuzz.log", options);
  options.skip_bad_lines = true;
  options.file_order = size % 2 == 0;
  contextslam::frontend::ParseCarmenLog(text, "fuzz.log", options);
  return 0;
}
