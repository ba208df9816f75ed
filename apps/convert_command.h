#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "frontend/ros_bag_reader.h"

namespace contextslam::apps {

// What `contextslam convert` was asked to do.
struct ConvertCommandOptions {
  std::string input;   // a CARMEN log or a ROS 1 bag (told apart by content)
  std::string output;  // ".bag": a ROS 1 bag; anything else a CARMEN log (".gz" compresses)
  frontend::BagTopicOptions bag;
};

// Adds the `convert` subcommand to 'app'; when it is chosen, RunConvertCommand(*options) runs it.
CLI::App* AddConvertCommand(CLI::App& app, ConvertCommandOptions* options);

// Reads the input and writes it in the output's format, printing a one-line summary. Returns
// the process exit code; a failure's reason goes to stderr as one line and nothing is written.
int RunConvertCommand(const ConvertCommandOptions& options);

}  // namespace contextslam::apps
