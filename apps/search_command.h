#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

// What `contextslam search` was asked to do.
struct SearchCommandOptions {
  std::string world_path;
  std::string products;      // comma-separated names of the catalog
  std::string catalog_path;  // "" : <world folder>/../search/<world name>-products.yaml
  std::string strategy = "context";
  std::uint64_t seed = 0;
  std::optional<int> people;
  std::string output_dir;
  std::string frames_dir;  // --frames: a PNG of the robot's map per second of robot time
  double max_time_s = 1800.0;
  bool tags_from_images = false;  // --tags-from-images: products read by the AprilTag detector
};

// Adds the `search` subcommand to 'app'; when it is chosen, RunSearchCommand(*options) runs it.
CLI::App* AddSearchCommand(CLI::App& app, SearchCommandOptions* options);

// Runs the closed-loop search, prints per product found or not, attempts and time, then the
// total, and writes search.json, search.png and search.clf.gz into the output folder. Returns
// the process exit code (0 also when a product was not found: that is a result, not an error).
int RunSearchCommand(const SearchCommandOptions& options);

// The catalog a world's search uses by default: <world folder>/../search/<name>-products.yaml,
// with a "-walkers" suffix of the name dropped (the same store with people).
std::string DefaultCatalogPath(const std::string& world_path, const std::string& world_name);

}  // namespace contextslam::apps
