#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

// What `contextslam eval` was asked to do: one trajectory against either a relations file or a
// log with TRUEPOS ground truth.
struct EvalCommandOptions {
  std::string trajectory_path;  // TUM trajectory (e.g. trajectory.tum written by `map`)
  std::string relations_path;   // --relations: Freiburg .relations file
  std::string truth_log_path;   // --truth: CARMEN log with TRUEPOS messages
  std::string world_path;       // --world: TRAJ is a map.yaml, compared with the world's walls
  double wall_tolerance_m = 0.1;
  bool json = false;  // print the figures as one JSON object
};

// Adds the `eval` subcommand to 'app'; when it is chosen, RunEvalCommand(*options) runs it.
CLI::App* AddEvalCommand(CLI::App& app, EvalCommandOptions* options);

// With --relations, prints the relative pose error of Kümmerle et al. 2009 (matched and
// unmatched relations, translational error mean ± std in m, rotational error mean ± std in deg);
// with --truth, the RMSE of Eq. 21, the heading RMSE, the largest error and the count. Bad
// input (missing file, bad TUM or relations line, nothing matched) fails with one
// "file:line: reason" line on stderr. Returns the process exit code.
int RunEvalCommand(const EvalCommandOptions& options);

}  // namespace contextslam::apps
