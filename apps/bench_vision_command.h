#pragma once

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

struct BenchVisionCommandOptions {
  int ocr_images = 200;
  std::uint64_t ocr_seed = 1000000;  // tuning used seeds below 1000
  int tag_images = 200;
  std::uint64_t tag_seed = 2000000;
  std::string dictionary;      // default: the shipped store words
  bool failures = false;       // list every miss and false detection
  std::string write_examples;  // folder to write the first few generated images into
};

// Adds the `bench-vision` subcommand to 'app'; when it is chosen, RunBenchVisionCommand runs it.
CLI::App* AddBenchVisionCommand(CLI::App& app, BenchVisionCommandOptions* options);

// OCR and AprilTag detection on generated images with ground truth: prints recall, precision,
// corner and pose errors and times as a table. Returns the process exit code.
int RunBenchVisionCommand(const BenchVisionCommandOptions& options);

}  // namespace contextslam::apps
