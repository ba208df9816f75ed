// A long run through the online session: the robot drives a store's route back and forth among
// its walking people for hours of robot time (the closed-loop world, which records no log), and
// every hour a table row says how memory and the time per filter update have moved. A session
// that runs for hours must stay bounded by the area it maps: after the first hour its peak
// memory should grow by less than 5 % an hour, and an update in the last hour should take
// within 10 % of one in the first.
//   cmake --build BUILD --target bench_soak && BUILD/bin/bench_soak [HOURS [WORLD.yaml [METHOD [SEED [MAP.pgm]]]]]
// Defaults: 8 hours, eval/worlds/grocery-store.yaml route 0, contextslam, seed 1. The session
// keeps no frames (SessionOptions::keep_frames), as a robot mapping for hours would run it; a
// snapshot is taken every 10 s of robot time, as a robot's planner reads the map. Per hour:
// frames and filter updates, resident and peak memory, the time of an update (mean, median,
// 90th percentile; processor time, with `fused` the online graph's work on the frame too), the deepest trajectory tree
// (Rbpf::HistoryTreeDepth), a snapshot's time, the map's tiles (its area: 64 × 64 cells each), its text landmarks, and
// the largest distance between a snapshot's pose and the true pose (the map's frame is the world's: the odometry starts
// at the true start); for `fused`, the online graph's keyframes, those that kept their scan (views) and its submaps.
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "eval/closed_loop_world.h"
#include "eval/route_follower.h"
#include "eval/world_loader.h"
#include "frontend/file_io.h"
#include "mapping/grid_image.h"
#include "pipeline/slam_session.h"

namespace {

using Clock = std::chrono::steady_clock;
using contextslam::pipeline::SessionOptions;
using contextslam::pipeline::SlamSession;

double ResidentMb() {
  std::ifstream statm("/proc/self/statm");
  double size_pages = 0.0;
  double resident_pages = 0.0;
  statm >> size_pages >> resident_pages;
  return resident_pages * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
}

double PeakResidentMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0 / 1e6;  // KiB on Linux
}

// This thread's processor time: unlike wall time, not lengthened by other work on the machine
// (or by the host of a virtual one), so hour 8 compares with hour 1. The session runs in this
// thread (one thread: SessionOptions::threads).
double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

int Fail(const std::string& message) {
  std::fprintf(stderr, "bench_soak: %s\n", message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const double hours = argc > 1 ? std::atof(argv[1]) : 8.0;
  const std::string world_path =
      argc > 2 ? argv[2] : std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/grocery-store.yaml";
  const std::string method_name = argc > 3 ? argv[3] : "contextslam";
  const auto seed = static_cast<std::uint64_t>(argc > 4 ? std::atoll(argv[4]) : 1);
  if (!(hours > 0.0 && hours <= 1000.0)) return Fail("HOURS must be in (0, 1000]");
  const auto method = contextslam::pipeline::ParseMethod(method_name);
  if (!method) return Fail("METHOD must be odometry, rbpf, contextslam or fused");
  auto world = contextslam::eval::LoadWorld(world_path);
  if (!world) return Fail(world.error().ToString());
  if (world.value().routes.empty()) return Fail(world_path + " has no route");

  contextslam::eval::ClosedLoopOptions world_options;
  world_options.seed = seed;
  world_options.record_log = false;
  contextslam::eval::ClosedLoopWorld store(world.value(), world_options);
  contextslam::eval::RouteFollowerOptions follower_options;
  follower_options.speed_mps = world.value().robot.speed_mps;
  follower_options.repeat = true;
  contextslam::eval::RouteFollower follower(world.value().routes[0], store.true_pose(), follower_options);

  SessionOptions session_options;
  session_options.method = *method;
  session_options.seed = seed;
  session_options.keep_frames = false;
  SlamSession session(session_options);

  std::printf("soak: %s, route 0, %zu people, %s, seed %llu, %.1f h of robot time\n", world_path.c_str(),
              store.people(), method_name.c_str(), static_cast<unsigned long long>(seed), hours);
  std::printf("%4s %8s %8s %8s %9s %9s %8s %9s %9s %9s %7s %9s %6s %6s %6s %7s %6s %6s %7s\n", "hour", "km", "frames",
              "updates", "rss MB", "peak MB", "peak +%", "update ms", "p50 ms", "p90 ms", "tree", "snap ms", "tiles",
              "texts", "err m", "wall s", "keys", "views", "submaps");
  constexpr double kControlStepS = 0.1;
  constexpr double kSnapshotEveryS = 10.0;
  const auto start = Clock::now();
  double next_snapshot_s = 0.0;
  constexpr double kBackOffS = 1.0;
  double backing_off_s = 0.0;
  double previous_peak_mb = 0.0;
  std::size_t previous_frames = 0;
  std::size_t previous_updates = 0;
  for (int hour = 1; hour <= static_cast<int>(std::ceil(hours)); ++hour) {
    const double hour_end_s = std::min(hours, static_cast<double>(hour)) * 3600.0;
    std::vector<double> update_ms;
    std::vector<double> snapshot_ms;
    std::size_t max_tree = 0;
    double max_error_m = 0.0;
    while (store.time_s() < hour_end_s - 1e-9) {
      follower.SetPose(store.true_pose());
      contextslam::eval::VelocityCommand command = follower.Step(kControlStepS);
      // A person standing in the way waits for the robot to leave it: back off for a moment.
      if (backing_off_s > 0.0) {
        command = {-0.2, 0.0};
        backing_off_s -= kControlStepS;
      }
      contextslam::eval::StepSensors sensors = store.Step(command.v_mps, command.w_radps, kControlStepS);
      if (sensors.collided) backing_off_s = kBackOffS;
      for (contextslam::frontend::SensorFrame& frame : sensors.frames) {
        const std::size_t updates_before = session.filter_updates();
        const double frame_start_ms = ThreadCpuMs();
        session.AddFrame(std::move(frame));
        const double ms = ThreadCpuMs() - frame_start_ms;
        if (session.filter_updates() > updates_before) update_ms.push_back(ms);
      }
      max_tree = std::max(max_tree, session.filter_history_tree_depth());
      if (store.time_s() >= next_snapshot_s) {
        const auto snapshot_start = Clock::now();
        const contextslam::pipeline::SessionSnapshot snapshot = session.Snapshot();
        snapshot_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - snapshot_start).count());
        const double error_m = (snapshot.pose.Translation() - store.true_pose().Translation()).norm();
        max_error_m = std::max(max_error_m, error_m);
        next_snapshot_s += kSnapshotEveryS;
      }
    }
    const contextslam::pipeline::SessionSnapshot last = session.Snapshot();
    const double peak_mb = PeakResidentMb();
    const double growth = hour > 1 ? 100.0 * (peak_mb - previous_peak_mb) / previous_peak_mb : 0.0;
    std::printf(
        "%4d %8.2f %8zu %8zu %9.1f %9.1f %8.2f %9.2f %9.2f %9.2f %7zu %9.3f %6zu %6zu %6.2f %7.0f %6zu %6zu %7zu\n",
        hour, store.distance_m() / 1e3, session.frames() - previous_frames, session.filter_updates() - previous_updates,
        ResidentMb(), peak_mb, growth, Mean(update_ms), Percentile(update_ms, 0.5), Percentile(update_ms, 0.9),
        max_tree, Mean(snapshot_ms), last.grid.TileCount(), last.landmarks.size(), max_error_m,
        std::chrono::duration<double>(Clock::now() - start).count(), last.fused ? last.trajectory.size() - 1 : 0,
        last.keyframe_views, last.submaps);
    std::fflush(stdout);
    previous_peak_mb = peak_mb;
    previous_frames = session.frames();
    previous_updates = session.filter_updates();
  }
  std::printf("collisions: %d\n", store.collisions());
  if (argc > 5) {
    const std::string pgm = contextslam::mapping::FormatPgm(
        contextslam::mapping::RenderGridImage(session.Snapshot().grid, contextslam::mapping::GridImageOptions{}));
    if (auto written = contextslam::frontend::WriteFileAtomically(argv[5], pgm); !written) {
      return Fail(written.error().ToString());
    }
  }
  return 0;
}
