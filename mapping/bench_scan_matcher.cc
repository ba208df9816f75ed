// The particle filter's inner loop on real data: the scan matcher's score, its hill climbing and
// the observation likelihood of the Gaussian proposal, against a map of the first 300 scans of
// the bundled Intel excerpt laid at their odometry poses; and the insertion of a scan into it.
//   cmake --build BUILD --target bench_scan_matcher && BUILD/bin/bench_scan_matcher
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "frontend/carmen_log_reader.h"
#include "frontend/sensor_frames.h"
#include "mapping/scan_inserter.h"
#include "mapping/scan_matcher.h"

namespace {

using contextslam::frontend::Pose2;
using contextslam::frontend::SensorFrame;
using contextslam::mapping::OccupancyGrid;
using contextslam::mapping::PreparedScan;
using contextslam::mapping::ScanMatcher;
using contextslam::mapping::ScanMatcherOptions;

constexpr std::size_t kMappedScans = 300;
constexpr std::size_t kMatchedScans = 50;

struct Scene {
  OccupancyGrid grid;
  std::vector<PreparedScan> scans;                          // the kMatchedScans scans after the mapped ones
  std::vector<contextslam::frontend::LaserScan> raw_scans;  // the same, as read
  std::vector<Pose2> poses;                                 // their odometry poses
};

const Scene& IntelScene() {
  static const Scene scene = [] {
    const std::string path = std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/samples/intel-excerpt.clf.gz";
    auto log = contextslam::frontend::ReadCarmenLog(path, {});
    if (!log) {
      std::fprintf(stderr, "%s\n", log.error().ToString().c_str());
      std::abort();
    }
    const std::vector<SensorFrame> frames = contextslam::frontend::BuildSensorFrames(std::move(log).value());
    if (frames.size() < kMappedScans + kMatchedScans) std::abort();
    Scene s;
    for (std::size_t i = 0; i < kMappedScans; ++i) {
      contextslam::mapping::InsertScan(frames[i].odometry.pose, frames[i].scan, {}, &s.grid);
    }
    for (std::size_t i = kMappedScans; i < kMappedScans + kMatchedScans; ++i) {
      s.scans.push_back(contextslam::mapping::PrepareScan(frames[i].scan, ScanMatcherOptions()));
      s.raw_scans.push_back(frames[i].scan);
      s.poses.push_back(frames[i].odometry.pose);
    }
    return s;
  }();
  return scene;
}

// Runs 'measure(matcher, grid, pose, scan)' once per iteration, cycling over the matched scans
// from their odometry poses.
template <typename Measure>
void OverMatchedScans(benchmark::State& state, Measure&& measure) {
  const Scene& scene = IntelScene();
  const ScanMatcher matcher{ScanMatcherOptions()};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(measure(matcher, scene.grid, scene.poses[i], scene.scans[i]));
    i = (i + 1) % kMatchedScans;
  }
}

void BM_Score(benchmark::State& state) {
  OverMatchedScans(state, [](const ScanMatcher& m, const OccupancyGrid& g, const Pose2& p, const PreparedScan& s) {
    return m.Score(g, p, s);
  });
}
BENCHMARK(BM_Score);

void BM_LogLikelihood(benchmark::State& state) {
  OverMatchedScans(state, [](const ScanMatcher& m, const OccupancyGrid& g, const Pose2& p, const PreparedScan& s) {
    return m.LogLikelihood(g, p, s);
  });
}
BENCHMARK(BM_LogLikelihood);

// One hill climb from the odometry pose, as each particle does per filter update.
void BM_Match(benchmark::State& state) {
  OverMatchedScans(state, [](const ScanMatcher& m, const OccupancyGrid& g, const Pose2& p, const PreparedScan& s) {
    return m.Match(g, p, s).score;
  });
}
BENCHMARK(BM_Match)->Unit(benchmark::kMicrosecond);

// Ray casting one scan into the map (a copy whose tiles the first pass makes its own, so that
// the loop measures the insertion, not the copy on write).
void BM_InsertScan(benchmark::State& state) {
  const Scene& scene = IntelScene();
  OccupancyGrid grid = scene.grid;
  std::size_t i = 0;
  for (auto _ : state) {
    contextslam::mapping::InsertScan(scene.poses[i], scene.raw_scans[i], {}, &grid);
    benchmark::ClobberMemory();
    i = (i + 1) % kMatchedScans;
  }
}
BENCHMARK(BM_InsertScan)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
