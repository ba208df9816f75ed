#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

// What `contextslam optimize` was asked to do.
struct OptimizeCommandOptions {
  std::string graph_path;       // g2o input (VERTEX_SE2, VERTEX_XY, EDGE_SE2, EDGE_SE2_XY, FIX)
  std::string output_path;      // -o: g2o output, written atomically
  int max_iterations = 100;     // --max-iterations
  std::string robust = "none";  // --robust: none, huber or cauchy, on every edge
  double robust_scale = 1.0;    // --robust-scale: the loss scale in standard deviations
};

// Adds the `optimize` subcommand to 'app'; when it is chosen, RunOptimizeCommand(*options) runs it.
CLI::App* AddOptimizeCommand(CLI::App& app, OptimizeCommandOptions* options);

// Reads the graph, optimizes it with backend::OptimizeGraph, prints the iterations, the
// initial and final cost and the time, and writes the optimized graph. Bad input fails with
// one "file:line: reason" line on stderr and writes nothing. Returns the process exit code.
int RunOptimizeCommand(const OptimizeCommandOptions& options);

}  // namespace contextslam::apps
