#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

// What `contextslam bench` was asked to do: a mapping run (as `contextslam map` does it),
// repeated 'repeat' times, measured.
struct BenchCommandOptions {
  std::string log_path;
  std::string method = "rbpf";   // odometry | rbpf | contextslam | fused
  std::optional<int> particles;  // rbpf.particles; the configuration's default when absent
  int threads = 1;
  unsigned seed = 0;
  int repeat = 1;
  // Feed the log frame by frame and time AddFrame and Snapshot (see RunOnlineBench).
  bool online = false;
  double snapshot_hz = 2.0;
  std::string online_trajectory;  // where --online writes the pose of each frame (TUM)
};

// Adds the `bench` subcommand to 'app'; when it is chosen, RunBenchCommand(*options) runs it.
CLI::App* AddBenchCommand(CLI::App& app, BenchCommandOptions* options);

// Runs RunMapCommand on the log into a temporary folder (removed afterwards) 'repeat' times,
// reads each run's report.json and prints a table: scans processed, filter updates, wall time
// (s, the median over the runs), time per filter update (median and 95th percentile, ms; the
// median over the runs of each), the real-time factor (log duration / wall time) and the peak
// resident memory of the process (MB). Returns the process exit code; a failure's reason goes
// to stderr as one line.
int RunBenchCommand(const BenchCommandOptions& options);

}  // namespace contextslam::apps
