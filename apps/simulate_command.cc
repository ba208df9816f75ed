#include "apps/simulate_command.h"

#include <cmath>
#include <iostream>

#include "eval/random_engine.h"
#include "eval/simulator.h"
#include "eval/world_loader.h"
#include "eval/world_population.h"
#include "eval/world_render.h"
#include "frontend/carmen_log_writer.h"
#include "frontend/file_io.h"

namespace contextslam::apps {
namespace {

int Fail(const std::string& reason) {
  std::cerr << "contextslam simulate: " << reason << "\n";
  return 1;
}

}  // namespace

CLI::App* AddSimulateCommand(CLI::App& app, SimulateCommandOptions* o) {
  CLI::App* sim = app.add_subcommand(
      "simulate", "Drive a route in a simulated world and write a CARMEN log with TRUEPOS and CONTEXT");
  sim->add_option("WORLD", o->world_path, "World file (YAML, version 1)")->required()->check(CLI::ExistingFile);
  sim->add_option("-o,--output", o->output_log, "CARMEN log to write (.gz to compress)");
  sim->add_option("--render", o->render_png,
                  "Draw the world (walls, texts, signs, products, people, routes) to this PNG");
  sim->add_option("--route", o->route, "Route index")->check(CLI::NonNegativeNumber)->capture_default_str();
  // 32 bits, as `map`'s seed: "-1" is an error, not 2^64 - 1.
  sim->add_option("--seed", o->seed, "Random seed (random landmarks and people, all noise)")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{4294967295}))
      ->capture_default_str();
  sim->add_option("--duration", o->duration_s,
                  "Robot time in seconds (default: drive the route once; longer runs drive it back and forth)")
      ->check(CLI::Range(1e-3, 1e6, "DURATION in 0.001..1000000"));
  sim->add_flag("--no-context", o->no_context, "Write no CONTEXT lines");
  return sim;
}

int RunSimulateCommand(const SimulateCommandOptions& options) {
  if (options.output_log.empty() && options.render_png.empty())
    return Fail("give -o LOG and/or --render PNG (see --help)");
  if (options.duration_s && !std::isfinite(*options.duration_s)) return Fail("--duration must be a finite number");
  auto world_or_error = eval::LoadWorld(options.world_path);
  if (!world_or_error) return Fail(world_or_error.error().ToString());
  const eval::World& world = world_or_error.value();

  if (!options.render_png.empty()) {
    std::mt19937_64 rng = eval::MakeEngine(options.seed, eval::RandomStream::kWorld);
    const eval::Population population = eval::PopulateWorld(world, rng);
    auto written = frontend::WriteFileAtomically(options.render_png, eval::RenderWorldPng(world, population));
    if (!written) return Fail(written.error().ToString());
    std::cout << "contextslam simulate: " << world.name << " -> " << options.render_png << "\n";
  }
  if (options.output_log.empty()) return 0;

  eval::SimulatorOptions sim_options;
  sim_options.route = options.route;
  sim_options.seed = options.seed;
  sim_options.duration_s = options.duration_s;
  sim_options.context = !options.no_context;
  auto sim_or_error = eval::Simulate(world, sim_options);
  if (!sim_or_error) return Fail(sim_or_error.error().ToString());
  const eval::Simulation& sim = sim_or_error.value();
  auto written = frontend::WriteCarmenLog(options.output_log, sim.log);
  if (!written) return Fail(written.error().ToString());
  std::cout << "contextslam simulate: " << world.name << " route " << options.route << " seed " << options.seed << ": "
            << eval::SummaryText(sim.summary) << (sim.summary.route_finished ? "" : " (route not finished)") << " -> "
            << options.output_log << "\n";
  return 0;
}

}  // namespace contextslam::apps
