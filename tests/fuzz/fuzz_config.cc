// libFuzzer target: the YAML configuration loader on any text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "pipeline/slam_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  contextslam::pipeline::ParseSlamConfig(text, "fuzz.yaml", contextslam::pipeline::SlamConfig{});
  return 0;
}
