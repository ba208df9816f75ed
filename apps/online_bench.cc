#include "apps/online_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <vector>

#include "frontend/file_io.h"
#include "frontend/trajectory_io.h"
#include "pipeline/log_frames.h"
#include "pipeline/slam_session.h"

namespace contextslam::apps {
namespace {

using Clock = std::chrono::steady_clock;

int Fail(const std::string& reason) {
  std::cerr << "contextslam bench: " << reason << "\n";
  return 1;
}

// The q-quantile (0..1) of 'values' by the nearest-rank method; 0 when empty.
double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

void PrintRow(const std::string& label, double value, int decimals) {
  std::printf("%-40s %14.*f\n", label.c_str(), decimals, value);
}

void PrintTimes(const std::string& what, const std::vector<double>& seconds) {
  PrintRow(what + " calls", static_cast<double>(seconds.size()), 0);
  PrintRow(what + ", median (ms)", 1e3 * Quantile(seconds, 0.5), 3);
  PrintRow(what + ", 99th percentile (ms)", 1e3 * Quantile(seconds, 0.99), 3);
  PrintRow(what + ", maximum (ms)", 1e3 * Quantile(seconds, 1.0), 3);
}

}  // namespace

int RunOnlineBench(const BenchCommandOptions& options) {
  const std::optional<pipeline::Method> method = pipeline::ParseMethod(options.method);
  if (!method) return Fail("unknown method '" + options.method + "'");
  if (!(options.snapshot_hz > 0.0)) return Fail("--snapshot-hz must be positive");
  pipeline::SessionOptions session_options;
  session_options.method = *method;
  session_options.threads = options.threads;
  session_options.seed = options.seed;
  if (options.particles) session_options.config.rbpf.particles = *options.particles;
  frontend::CarmenReadReport report;
  auto frames = pipeline::ReadLogFrames(options.log_path, session_options.config.log, &report);
  if (!frames) return Fail(frames.error().ToString());

  pipeline::SlamSession session(session_options);
  std::vector<double> add_s, snapshot_s;
  std::vector<frontend::StampedPose> online;
  const double period = 1.0 / options.snapshot_hz;
  double next_snapshot = frames.value().front().timestamp_s;
  pipeline::SessionSnapshot last;
  for (const frontend::SensorFrame& frame : frames.value()) {
    const auto start = Clock::now();
    session.AddFrame(frame);
    add_s.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    online.push_back({frame.timestamp_s, session.CurrentPose()});
    if (frame.timestamp_s >= next_snapshot) {
      const auto snapshot_start = Clock::now();
      last = session.Snapshot();
      snapshot_s.push_back(std::chrono::duration<double>(Clock::now() - snapshot_start).count());
      next_snapshot = frame.timestamp_s + period;
    }
  }
  double total_add = 0.0, total_snapshot = 0.0;
  for (double s : add_s) total_add += s;
  for (double s : snapshot_s) total_snapshot += s;

  std::cout << "contextslam bench --online: " << options.log_path << ", method " << options.method << ", "
            << options.threads << " thread(s), seed " << options.seed << ", snapshots at " << options.snapshot_hz
            << " Hz of log time\n";
  PrintRow("frames", static_cast<double>(add_s.size()), 0);
  PrintTimes("AddFrame", add_s);
  PrintTimes("Snapshot", snapshot_s);
  PrintRow("AddFrame, total (s)", total_add, 3);
  PrintRow("Snapshot, total (s)", total_snapshot, 3);
  PrintRow("log duration (s)", frames.value().back().timestamp_s - frames.value().front().timestamp_s, 1);
  PrintRow("graph solves", static_cast<double>(last.graph_solves), 0);
  PrintRow("loop closures", static_cast<double>(last.loop_closures), 0);
  if (!options.online_trajectory.empty()) {
    std::stable_sort(online.begin(), online.end(),
                     [](const auto& a, const auto& b) { return a.timestamp_s < b.timestamp_s; });
    auto written = frontend::WriteFileAtomically(options.online_trajectory, frontend::FormatTum(online));
    if (!written) return Fail(written.error().ToString());
  }
  return 0;
}

}  // namespace contextslam::apps
