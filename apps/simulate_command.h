#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

// What `contextslam simulate` was asked to do.
struct SimulateCommandOptions {
  std::string world_path;
  std::string output_log;  // -o: the CARMEN log to write (.gz compresses)
  std::string render_png;  // --render: a picture of the world instead of (or besides) a log
  int route = 0;
  std::uint64_t seed = 0;
  std::optional<double> duration_s;
  bool no_context = false;
};

// Adds the `simulate` subcommand to 'app'; when it is chosen, RunSimulateCommand(*options) runs it.
CLI::App* AddSimulateCommand(CLI::App& app, SimulateCommandOptions* options);

// Loads the world, writes the picture (--render) and/or drives the route and writes the log
// (-o), printing a one-line summary. Returns the process exit code; a failure's reason goes to
// stderr as one line.
int RunSimulateCommand(const SimulateCommandOptions& options);

}  // namespace contextslam::apps
