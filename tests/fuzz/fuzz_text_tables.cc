// libFuzzer target: the TUM trajectory and relations readers on any text.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "eval/trajectory_metrics.h"
#include "frontend/trajectory_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  contextslam::frontend::ParseTum(text, "fuzz.tum");
  contextslam::eval::ParseRelations(text, "fuzz.relations");
  return 0;
}
