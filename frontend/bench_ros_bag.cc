// Reading and converting the Intel Research Lab recording (13,631 scans, 26,915 odometry
// readings) as a ROS 1 bag and as a CARMEN log; the target is under 1 s of wall time for each.
// Peak memory: /usr/bin/time -v build/bin/contextslam convert intel.orig.bag -o intel.clf
//   cmake --build BUILD --target bench_ros_bag && BUILD/bin/bench_ros_bag
// Needs ../shared/data/ (the bags and the CARMEN logs); skips each benchmark without it.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "frontend/carmen_log_reader.h"
#include "frontend/carmen_log_writer.h"
#include "frontend/ros_bag_reader.h"
#include "frontend/ros_bag_writer.h"

namespace {

using namespace contextslam::frontend;

const std::string kData = std::string(CONTEXTSLAM_SOURCE_DIR) + "/../shared/data";
const std::string kIntelBag = kData + "/bags/intel.orig.bag";
const std::string kIntelCarmen = kData + "/carmen/intel.clf.gz";

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bench-ros-bag-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

bool Available(benchmark::State& state, const std::string& path) {
  if (std::filesystem::exists(path)) return true;
  state.SkipWithError((path + " is absent").c_str());
  return false;
}

void Count(benchmark::State& state, const CarmenLog& log) {
  state.counters["messages"] = static_cast<double>(log.messages.size());
}

void BM_ReadIntelBag(benchmark::State& state) {
  if (!Available(state, kIntelBag)) return;
  for (auto _ : state) {
    auto log = ReadRosBag(kIntelBag, {}, {});
    if (!log) state.SkipWithError(log.error().ToString().c_str());
    if (log) Count(state, log.value());
  }
}
BENCHMARK(BM_ReadIntelBag)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ConvertIntelBagToCarmen(benchmark::State& state) {
  if (!Available(state, kIntelBag)) return;
  const std::string out = TempPath("intel.clf");
  for (auto _ : state) {
    auto log = ReadRosBag(kIntelBag, {}, {});
    if (!log || !WriteCarmenLog(out, log.value())) state.SkipWithError("conversion failed");
  }
  std::filesystem::remove(out);
}
BENCHMARK(BM_ConvertIntelBagToCarmen)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ConvertIntelCarmenToBag(benchmark::State& state) {
  if (!Available(state, kIntelCarmen)) return;
  const std::string out = TempPath("intel.bag");
  for (auto _ : state) {
    auto log = ReadCarmenLog(kIntelCarmen, {});
    if (!log || !WriteRosBag(out, log.value())) state.SkipWithError("conversion failed");
    if (log) Count(state, log.value());
  }
  std::filesystem::remove(out);
}
BENCHMARK(BM_ConvertIntelCarmenToBag)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
