#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

struct InfoCommandOptions {
  std::string input;  // a CARMEN log or a ROS 1 bag
};

// Adds the `info` subcommand to 'app'; when it is chosen, RunInfoCommand(*options) runs it.
CLI::App* AddInfoCommand(CLI::App& app, InfoCommandOptions* options);

// Prints the log's streams (topics or message names, types, counts, rates), its duration and
// its lasers' geometry to stdout. Returns the process exit code.
int RunInfoCommand(const InfoCommandOptions& options);

}  // namespace contextslam::apps
