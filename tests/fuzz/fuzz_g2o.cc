// libFuzzer target: the g2o reader on any text, and the optimizer on what it accepts.
#include <cstddef>
#include <cstdint>
#include <string>

#include "backend/g2o_io.h"
#include "backend/graph_optimizer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto graph = contextslam::backend::ParseG2o(text, "fuzz.g2o");
  if (graph && graph.value().poses.size() + graph.value().landmarks.size() <= 64) {
    contextslam::backend::GraphOptimizerOptions options;
    options.max_iterations = 5;
    contextslam::backend::OptimizeGraph(options, "fuzz.g2o", &graph.value());
  }
  return 0;
}
