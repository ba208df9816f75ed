#include "apps/optimize_command.h"

#include <cstdio>
#include <iostream>
#include <optional>

#include "backend/g2o_io.h"
#include "backend/graph_optimizer.h"

namespace contextslam::apps {
namespace {

int Fail(const std::string& reason) {
  std::cerr << "contextslam optimize: " << reason << "\n";
  return 1;
}

// 'value' in %.*g form with 'digits' significant digits.
std::string General(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

}  // namespace

CLI::App* AddOptimizeCommand(CLI::App& app, OptimizeCommandOptions* o) {
  CLI::App* optimize = app.add_subcommand(
      "optimize", "Optimize a 2D g2o pose graph (VERTEX_SE2, VERTEX_XY, EDGE_SE2, EDGE_SE2_XY, FIX) with Ceres");
  optimize->add_option("GRAPH", o->graph_path, "g2o pose graph to optimize")->required();
  optimize->add_option("-o,--output", o->output_path, "Where to write the optimized g2o graph")->required();
  optimize->add_option("--max-iterations", o->max_iterations, "Levenberg-Marquardt iterations at most")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  optimize->add_option("--robust", o->robust, "Robust loss on every edge: none, huber or cauchy")
      ->check(CLI::IsMember({"none", "huber", "cauchy"}))
      ->capture_default_str();
  optimize->add_option("--robust-scale", o->robust_scale, "Scale of the robust loss, in standard deviations")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return optimize;
}

int RunOptimizeCommand(const OptimizeCommandOptions& options) {
  const std::optional<backend::RobustLoss> loss = backend::ParseRobustLoss(options.robust);
  if (!loss) return Fail("--robust must be none, huber or cauchy, not '" + options.robust + "'");
  auto graph = backend::ReadG2o(options.graph_path);
  if (!graph) return Fail(graph.error().ToString());
  if (graph.value().pose_edges.empty() && graph.value().landmark_edges.empty()) {
    return Fail(options.graph_path + ": holds no edge: there is nothing to optimize");
  }

  if (*loss != backend::RobustLoss::kNone) {  // g2o text has no robust flag: it is all or nothing here
    for (auto& e : graph.value().pose_edges) e.robust = true;
    for (auto& e : graph.value().landmark_edges) e.robust = true;
  }
  backend::GraphOptimizerOptions optimizer_options;
  optimizer_options.max_iterations = options.max_iterations;
  optimizer_options.robust_loss = *loss;
  optimizer_options.robust_scale = options.robust_scale;
  const auto summary = backend::OptimizeGraph(optimizer_options, options.graph_path, &graph.value());
  if (!summary) return Fail(summary.error().ToString());
  const backend::OptimizationSummary& s = summary.value();
  if (!s.usable) return Fail(options.graph_path + ": the solver found no usable solution: " + s.report);

  std::cout << "graph: " << graph.value().poses.size() << " poses, " << graph.value().landmarks.size() << " landmarks, "
            << graph.value().pose_edges.size() + graph.value().landmark_edges.size() << " edges\n"
            << "iterations: " << s.iterations << "\n"
            << "initial cost: " << General(s.initial_cost, 10) << "\n"
            << "final cost: " << General(s.final_cost, 10) << "\n"
            << "time: " << General(s.time_s, 4) << " s\n";
  const auto written = backend::WriteG2o(options.output_path, graph.value());
  if (!written) return Fail(written.error().ToString());
  return 0;
}

}  // namespace contextslam::apps
