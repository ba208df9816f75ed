#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

// What `contextslam search-table` was asked to do.
struct SearchTableCommandOptions {
  std::string table_path;
  std::string output_dir;
  int jobs = 1;
};

// Adds the `search-table` subcommand to 'app'; when it is chosen, RunSearchTableCommand runs it.
CLI::App* AddSearchTableCommand(CLI::App& app, SearchTableCommandOptions* options);

// Runs the table's trials not yet in the output folder, then prints the table and writes it to
// DIR/table.md. Returns the process exit code: 1 when a trial failed to run.
int RunSearchTableCommand(const SearchTableCommandOptions& options);

}  // namespace contextslam::apps
