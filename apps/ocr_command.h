#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

struct OcrCommandOptions {
  std::string image;       // one colour image, or
  std::string frames_dir;  // a folder of <timestamp>.png (+ .depth.png, intrinsics.yaml)
  std::string depth;       // registered 16-bit depth in millimetres (with image)
  std::string intrinsics;  // camera YAML (with depth; default in frames mode: DIR/intrinsics.yaml)
  std::string dictionary;  // default: the shipped data/dictionary/store-words.txt
  bool all_words = false;  // no dictionary filter
  bool json = false;
  std::string log;     // frames mode: the CARMEN log to merge into
  std::string output;  // frames mode: the merged log
};

// Adds the `ocr` subcommand to 'app'; when it is chosen, RunOcrCommand(*options) runs it.
CLI::App* AddOcrCommand(CLI::App& app, OcrCommandOptions* options);

// Reads the text of one image and prints the context found (text, reading, confidence, box,
// robot-frame position with depth), or, with --frames, writes a copy of a CARMEN log with a
// CONTEXT line per frame merged in by timestamp. Returns the process exit code.
int RunOcrCommand(const OcrCommandOptions& options);

}  // namespace contextslam::apps
