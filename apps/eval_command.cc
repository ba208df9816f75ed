#include "apps/eval_command.h"

#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "eval/map_wall_fit.h"
#include "eval/trajectory_metrics.h"
#include "eval/world_loader.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/file_io.h"
#include "frontend/sensor_frames.h"
#include "frontend/trajectory_io.h"

namespace contextslam::apps {
namespace {

int Fail(const std::string& reason) {
  std::cerr << "contextslam eval: " << reason << "\n";
  return 1;
}

// 'value' with 'decimals' digits after the point.
std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

int EvaluateRelations(const EvalCommandOptions& options, const std::vector<frontend::StampedPose>& trajectory) {
  auto relations = eval::ReadRelations(options.relations_path);
  if (!relations) return Fail(relations.error().ToString());
  const eval::RelativePoseErrorResult r = eval::RelativePoseError(trajectory, relations.value());
  if (r.matched == 0) {
    return Fail(frontend::InputError{options.relations_path, 0,
                                     "no relation matched: none of its " + std::to_string(relations.value().size()) +
                                         " relations has both timestamps among the " +
                                         std::to_string(trajectory.size()) + " poses of " + options.trajectory_path}
                    .ToString());
  }
  if (options.json) {
    const nlohmann::json out = {
        {"trajectory", options.trajectory_path},
        {"relations", options.relations_path},
        {"matched", r.matched},
        {"unmatched", r.unmatched},
        {"translation_error_m", {{"mean", r.translation_mean_m}, {"std", r.translation_std_m}}},
        {"rotation_error_deg", {{"mean", r.rotation_mean_deg}, {"std", r.rotation_std_deg}}},
    };
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::cout << "relations: " << r.matched << " matched, " << r.unmatched << " unmatched (of "
            << relations.value().size() << " in " << options.relations_path << ")\n"
            << "translational error: " << Fixed(r.translation_mean_m, 4) << " ± " << Fixed(r.translation_std_m, 4)
            << " m"
            << "\n"
            << "rotational error: " << Fixed(r.rotation_mean_deg, 3) << " ± " << Fixed(r.rotation_std_deg, 3) << " deg"
            << "\n";
  return 0;
}

int EvaluateTruth(const EvalCommandOptions& options, const std::vector<frontend::StampedPose>& trajectory) {
  auto log = frontend::ReadCarmenLog(options.truth_log_path, frontend::CarmenReadOptions{});
  if (!log) return Fail(log.error().ToString());
  std::vector<frontend::StampedPose> truth;
  for (const frontend::CarmenTruePose& t : frontend::TruePoses(log.value())) {
    truth.push_back({t.stamp.timestamp_s, t.true_pose});
  }
  if (truth.empty()) return Fail(options.truth_log_path + ": holds no TRUEPOS message (no ground truth)");
  const eval::AbsoluteTrajectoryResult r = eval::AbsoluteTrajectoryRmse(trajectory, truth);
  if (r.count == 0) {
    return Fail(options.trajectory_path + ": no pose lies within the time span of the TRUEPOS messages of " +
                options.truth_log_path);
  }
  if (options.json) {
    const nlohmann::json out = {
        {"trajectory", options.trajectory_path},
        {"truth", options.truth_log_path},
        {"count", r.count},
        {"unmatched", r.unmatched},
        {"rmse_m", r.rmse_m},
        {"aligned_rmse_m", r.aligned_rmse_m},
        {"heading_rmse_deg", r.heading_rmse_deg},
        {"max_error_m", r.max_error_m},
    };
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::cout << "poses: " << r.count << " compared, " << r.unmatched << " outside the ground truth's time span\n"
            << "RMSE (Eq. 21): " << Fixed(r.rmse_m, 4) << " m"
            << "\n"
            << "aligned RMSE: " << Fixed(r.aligned_rmse_m, 4) << " m (after the best rigid alignment to the truth)"
            << "\n"
            << "heading RMSE: " << Fixed(r.heading_rmse_deg, 3) << " deg"
            << "\n"
            << "max error: " << Fixed(r.max_error_m, 4) << " m"
            << "\n";
  return 0;
}

int EvaluateMapWalls(const EvalCommandOptions& options) {
  auto world = eval::LoadWorld(options.world_path);
  if (!world) return Fail(world.error().ToString());
  auto fit = eval::FitMapFileToWalls(options.trajectory_path, world.value(), options.wall_tolerance_m);
  if (!fit) return Fail(fit.error().ToString());
  const eval::MapWallFit& f = fit.value();
  if (options.json) {
    const nlohmann::json out = {{"map", options.trajectory_path},          {"world", options.world_path},
                                {"tolerance_m", options.wall_tolerance_m}, {"occupied_cells", f.occupied},
                                {"off_wall_cells", f.off_walls},           {"off_wall_share", f.OffWallShare()}};
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::cout << "occupied cells: " << f.occupied << ", farther than " << options.wall_tolerance_m
            << " m from every true wall: " << f.off_walls << " (" << Fixed(100.0 * f.OffWallShare(), 2) << " %)\n"
            << "after moving the map by (" << Fixed(f.alignment.x_m, 3) << " m, " << Fixed(f.alignment.y_m, 3) << " m, "
            << Fixed(f.alignment.theta_rad * 180.0 / M_PI, 2) << " deg), the best fit to the walls\n";
  return 0;
}

}  // namespace

CLI::App* AddEvalCommand(CLI::App& app, EvalCommandOptions* o) {
  CLI::App* eval = app.add_subcommand(
      "eval",
      "Accuracy of a TUM trajectory: relative error against a relations file (Kuemmerle et al. 2009) "
      "or RMSE (Eq. 21) against the TRUEPOS ground truth of a log");
  eval->add_option("TRAJ", o->trajectory_path, "TUM trajectory (timestamp x y z qx qy qz qw)")->required();
  CLI::Option* relations = eval->add_option("--relations", o->relations_path,
                                            "Freiburg relations file (timestamp1 timestamp2 x y z roll pitch yaw)");
  CLI::Option* truth = eval->add_option("--truth", o->truth_log_path, "CARMEN log with TRUEPOS ground truth");
  CLI::Option* world = eval->add_option(
      "--world", o->world_path,
      "Simulated world: TRAJ is then a map.yaml (of a log simulated in it), and the share of its occupied "
      "cells off the true walls is printed");
  eval->add_option("--wall-tolerance", o->wall_tolerance_m, "With --world: how far from a wall a cell is off it, m")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  relations->excludes(truth);
  truth->excludes(relations);
  world->excludes(relations);
  world->excludes(truth);
  eval->add_flag("--json", o->json, "Print the figures as one JSON object");
  return eval;
}

int RunEvalCommand(const EvalCommandOptions& options) {
  if (!options.world_path.empty()) return EvaluateMapWalls(options);
  if (options.relations_path.empty() == options.truth_log_path.empty()) {
    return Fail("give exactly one of --relations FILE, --truth LOG or --world WORLD (see --help)");
  }
  auto text = frontend::ReadWholeFile(options.trajectory_path);
  if (!text) return Fail(text.error().ToString());
  auto trajectory = frontend::ParseTum(text.value(), options.trajectory_path);
  if (!trajectory) return Fail(trajectory.error().ToString());
  if (trajectory.value().empty()) return Fail(options.trajectory_path + ": holds no pose");
  if (!options.relations_path.empty()) return EvaluateRelations(options, trajectory.value());
  return EvaluateTruth(options, trajectory.value());
}

}  // namespace contextslam::apps
