// Throughput of the simulator: 10 minutes of robot time in the `mixed` world (45 random people,
// 10 Hz lidar of 271 beams, context camera), the target being under 5 s of wall time.
//   cmake --build BUILD --target bench_simulator && BUILD/bin/bench_simulator
#include <string>

#include <benchmark/benchmark.h>

#include "eval/simulator.h"
#include "eval/world_loader.h"
#include "frontend/carmen_log_writer.h"

namespace {

using contextslam::eval::World;

const World& MixedWorld() {
  static const World world = [] {
    auto loaded = contextslam::eval::LoadWorld(std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/mixed.yaml");
    if (!loaded) {
      std::fprintf(stderr, "%s\n", loaded.error().ToString().c_str());
      std::abort();
    }
    return loaded.value();
  }();
  return world;
}

// Simulation only (the log in memory).
void BM_SimulateMixedTenMinutes(benchmark::State& state) {
  const World& world = MixedWorld();
  contextslam::eval::SimulatorOptions options;
  options.seed = 1;
  options.duration_s = 600.0;
  for (auto _ : state) {
    auto sim = contextslam::eval::Simulate(world, options);
    benchmark::DoNotOptimize(sim.ok());
    state.counters["scans"] = static_cast<double>(sim.value().summary.scans);
    state.counters["people"] = static_cast<double>(sim.value().summary.people);
  }
}
BENCHMARK(BM_SimulateMixedTenMinutes)->Unit(benchmark::kMillisecond)->Iterations(3);

// Simulation plus formatting the CARMEN text (what `contextslam simulate` does before writing).
void BM_SimulateAndFormatMixedTenMinutes(benchmark::State& state) {
  const World& world = MixedWorld();
  contextslam::eval::SimulatorOptions options;
  options.seed = 1;
  options.duration_s = 600.0;
  for (auto _ : state) {
    auto sim = contextslam::eval::Simulate(world, options);
    const std::string text = contextslam::frontend::FormatCarmenLog(sim.value().log);
    benchmark::DoNotOptimize(text.size());
    state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
  }
}
BENCHMARK(BM_SimulateAndFormatMixedTenMinutes)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
