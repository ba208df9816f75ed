#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

// What `contextslam train-legs` was asked to do.
struct TrainLegsCommandOptions {
  std::vector<std::string> worlds;       // trained on (with the training seeds)
  std::vector<std::string> test_worlds;  // --test-world: only scored (with the test seeds)
  std::string output_model;              // -o
  std::vector<std::uint64_t> seeds = {101, 102};
  std::vector<std::uint64_t> test_seeds = {1};
  std::size_t scan_stride = 10;  // keep every n-th scan of a run
  int trees = 40;
  std::uint64_t forest_seed = 1;
  double threshold = 0.5;
};

// Adds the `train-legs` subcommand to 'app'.
CLI::App* AddTrainLegsCommand(CLI::App& app, TrainLegsCommandOptions* options);

// Simulates every route of every world with the training seeds, trains the leg forest on the
// labelled clusters, writes it, and prints per-cluster precision and recall on the training data,
// on held-out seeds of the training worlds and on the test worlds. Returns the exit code.
int RunTrainLegsCommand(const TrainLegsCommandOptions& options);

}  // namespace contextslam::apps
