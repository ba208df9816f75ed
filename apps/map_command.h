#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "frontend/ros_bag_reader.h"

namespace contextslam::apps {

// What `contextslam map` was asked to do; command-line values override the configuration file.
struct MapCommandOptions {
  std::string log_path;
  std::string output_dir;
  std::string config_path;
  std::string method = "odometry";
  int threads = 1;
  unsigned seed = 0;
  bool print_config = false;
  bool online_graph = false;  // --method fused: also run the pose graph online (report.json: online)
  // Overrides of configuration keys given as flags.
  bool skip_bad_lines = false;
  bool file_order = false;
  bool strict = false;
  std::optional<double> reorder_window_s;
  std::optional<double> max_range_m;
  std::optional<double> resolution_m;
  // Which topics and frames of a ROS bag to read.
  frontend::BagTopicOptions bag;
};

// Adds --scan-topic, --odom-topic, --odom-frame, --base-frame and --context-topic to 'command'.
void AddBagTopicOptions(CLI::App& command, frontend::BagTopicOptions* topics);

// Adds the `map` subcommand to 'app'; when it is chosen, RunMapCommand(*options) runs it.
CLI::App* AddMapCommand(CLI::App& app, MapCommandOptions* options);

// Builds the map and writes DIR/{map.pgm, map.yaml, trajectory.tum, map.png, report.json}.
// Bad input stops it before anything is written. Returns the process exit code; the reason of
// a failure goes to stderr as one line.
int RunMapCommand(const MapCommandOptions& options);

}  // namespace contextslam::apps
