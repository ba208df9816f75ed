#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

// What `contextslam legs` was asked to do.
struct LegsCommandOptions {
  std::string log_path;
  std::string output_dir;
  std::string model_path;  // --model; "" is the shipped model
  double threshold = 0.5;
  int pictures = 4;  // scans drawn into scans.png
};

// Adds the `legs` subcommand to 'app'.
CLI::App* AddLegsCommand(CLI::App& app, LegsCommandOptions* options);

// Runs the leg detector on every scan of the log and writes DIR/detections.jsonl (one line per
// scan: timestamp, each person's centre in the laser frame and confidence) and DIR/scans.png
// (a few scans, the clusters coloured). Returns the exit code.
int RunLegsCommand(const LegsCommandOptions& options);

}  // namespace contextslam::apps
