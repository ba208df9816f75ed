// Throughput of the simulator: 10 minutes of robot time in the `mixed` world (45 random people,
// 10 Hz lidar of 271 beams, context camera), the target being under 5 s of wall time; and the
// same in the closed loop, stepped by 0.1 s commands, reported as robot seconds per wall second.
//   cmake --build BUILD --target bench_simulator && BUILD/bin/bench_simulator
#include <string>

#include <benchmark/benchmark.h>

#include "eval/closed_loop_world.h"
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

// The closed loop: 6000 steps of 0.1 s, driving a wide arc (walls stop it now and then, people
// wait for it), with the frames and product sightings each step returns.
void BM_ClosedLoopMixedTenMinutes(benchmark::State& state) {
  const World& world = MixedWorld();
  contextslam::eval::ClosedLoopOptions options;
  options.seed = 1;
  for (auto _ : state) {
    contextslam::eval::ClosedLoopWorld sim(world, options);
    std::size_t frames = 0;
    for (int i = 0; i < 6000; ++i) {
      const double w = (i / 100) % 2 == 0 ? 0.3 : -0.2;  // alternate turns every 10 s
      frames += sim.Step(0.4, w, 0.1).frames.size();
    }
    benchmark::DoNotOptimize(frames);
    state.counters["frames"] = static_cast<double>(frames);
    state.counters["collisions"] = sim.collisions();
    state.counters["robot_s_per_s"] = benchmark::Counter(sim.time_s(), benchmark::Counter::kIsIterationInvariantRate);
  }
}
BENCHMARK(BM_ClosedLoopMixedTenMinutes)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
