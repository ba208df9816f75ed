#include "apps/map_command.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "apps/map_config.h"
#include "apps/map_report.h"
#include "apps/progress_bar.h"
#include "backend/fusion.h"
#include "backend/g2o_io.h"
#include "backend/fused_map.h"
#include "backend/smooth_scan_refinement.h"
#include "frontend/file_io.h"
#include "frontend/odometry_repair.h"
#include "frontend/sensor_frames.h"
#include "frontend/trajectory_io.h"
#include "mapping/dead_reckoning_mapper.h"
#include "mapping/grid_image.h"
#include "mapping/map_picture.h"
#include "mapping/rbpf.h"
#include "mapping/scan_refinement.h"

namespace contextslam::apps {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double PeakMemoryMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

int Fail(const std::string& reason) {
  std::cerr << "contextslam map: " << reason << "\n";
  return 1;
}

frontend::Result<MapConfig> EffectiveConfig(const MapCommandOptions& options) {
  MapConfig config;
  if (!options.config_path.empty()) {
    auto loaded = LoadMapConfig(options.config_path, config);
    if (!loaded) return loaded.error();
    config = loaded.value();
  }
  if (options.skip_bad_lines) config.log.skip_bad_lines = true;
  if (options.file_order) config.log.file_order = true;
  if (options.strict) config.log.strict = true;
  if (options.reorder_window_s) config.log.reorder_window_s = *options.reorder_window_s;
  if (options.max_range_m) config.log.laser.max_range_m = *options.max_range_m;
  if (options.resolution_m) config.grid.resolution_m = *options.resolution_m;
  if (const std::string invalid = ValidateMapConfig(config); !invalid.empty()) {
    return frontend::InputError{"command line", 0, invalid};
  }
  return config;
}

// One map and what comes with it: the grid, a pose per scan, the text landmarks.
struct MapProduct {
  mapping::MappingResult result;
  std::vector<mapping::ContextLandmark> landmarks;
  bool has_context = false;
};

std::vector<frontend::Pose2> Poses(const std::vector<frontend::StampedPose>& trajectory) {
  std::vector<frontend::Pose2> poses;
  poses.reserve(trajectory.size());
  for (const auto& p : trajectory) poses.push_back(p.pose);
  return poses;
}

// The landmarks moved rigidly by 'by' (a position p becomes by ⊕ p), covariances turned with them.
std::vector<mapping::ContextLandmark> MovedLandmarks(std::vector<mapping::ContextLandmark> landmarks,
                                                     const frontend::Pose2& by) {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(by.theta_rad).toRotationMatrix();
  for (mapping::ContextLandmark& landmark : landmarks) {
    landmark.mean_m = by.TransformPoint(landmark.mean_m);
    landmark.covariance = r * landmark.covariance * r.transpose();
  }
  return landmarks;
}

// The poses in time order, those of equal stamps in frame order. Frames follow each sensor's
// file order, whose stamps may step back (see frontend::CarmenReadOptions); a TUM file is read
// as a time series.
std::vector<frontend::StampedPose> SortedByTime(std::vector<frontend::StampedPose> trajectory) {
  std::stable_sort(trajectory.begin(), trajectory.end(),
                   [](const auto& a, const auto& b) { return a.timestamp_s < b.timestamp_s; });
  return trajectory;
}

// map.pgm, map.yaml, trajectory.tum, map.png and (with context) context.json of 'product',
// named under 'prefix'.
std::vector<std::pair<std::string, std::string>> ProductFiles(const MapProduct& product, const mapping::GridImage& image,
                                                              const MapConfig& config, const std::string& label,
                                                              const std::string& title, const std::string& prefix) {
  std::vector<mapping::PictureLandmark> marks;
  for (const auto& l : product.landmarks) marks.push_back({l.mean_m, l.text});
  std::vector<std::pair<std::string, std::string>> files = {
      {prefix + "map.pgm", mapping::FormatPgm(image)},
      {prefix + "map.yaml", mapping::FormatMapYaml(image, "map.pgm", config.map_image)},
      {prefix + "trajectory.tum", frontend::FormatTum(SortedByTime(product.result.trajectory))},
      {prefix + "map.png",
       mapping::RenderMapPng(image, {{Poses(product.result.trajectory), {30, 100, 220}, label}}, marks, title)},
  };
  if (product.has_context) files.emplace_back(prefix + "context.json", ContextMapJson(product.landmarks).dump(2) + "\n");
  return files;
}

}  // namespace

CLI::App* AddMapCommand(CLI::App& app, MapCommandOptions* o) {
  CLI::App* map = app.add_subcommand("map", "Build a map from a CARMEN log (plain or .gz)");
  map->add_option("LOG", o->log_path, "CARMEN log file")->check(CLI::ExistingFile);
  map->add_option("-o,--output", o->output_dir, "Output folder (created if needed)");
  map->add_option("--config", o->config_path, "YAML configuration (see --print-config)")->check(CLI::ExistingFile);
  map->add_option("--method", o->method, "Mapping method")
      ->check(CLI::IsMember({"odometry", "rbpf", "contextslam", "fused"}))
      ->capture_default_str();
  map->add_option("--threads", o->threads, "Worker threads")->check(CLI::PositiveNumber)->capture_default_str();
  map->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  map->add_flag("--print-config", o->print_config, "Print the effective configuration as YAML and exit");
  map->add_flag("--skip-bad-lines", o->skip_bad_lines, "Skip bad log lines (listed in report.json) instead of stopping");
  map->add_flag("--file-order", o->file_order, "Keep the file's message order (no time reordering)");
  map->add_flag("--strict", o->strict, "Treat any backward timestamp step as a bad line");
  map->add_option("--reorder-window", o->reorder_window_s, "Reorder window in seconds (log.reorder_window_s)");
  map->add_option("--max-range", o->max_range_m, "Ranges at or beyond this are no-returns, metres (log.max_range_m)");
  map->add_option("--resolution", o->resolution_m, "Grid cell size in metres (grid.resolution_m)");
  return map;
}

int RunMapCommand(const MapCommandOptions& options) {
  const auto start = Clock::now();
  auto config_or_error = EffectiveConfig(options);
  if (!config_or_error) return Fail(config_or_error.error().ToString());
  const MapConfig& config = config_or_error.value();
  if (options.print_config) {
    std::cout << MapConfigToYaml(config);
    return 0;
  }
  if (options.log_path.empty()) return Fail("LOG is required (see --help)");
  if (options.output_dir.empty()) return Fail("-o DIR is required (see --help)");

  auto log_or_error = frontend::ReadCarmenLog(options.log_path, config.log);
  if (!log_or_error) return Fail(log_or_error.error().ToString());
  const frontend::CarmenReadReport log_report = log_or_error.value().report;
  std::vector<frontend::SensorFrame> frames = frontend::BuildSensorFrames(std::move(log_or_error.value()));
  log_or_error = frontend::InputError{};  // the frames hold all that is needed: free the log
  if (frames.empty()) return Fail(options.log_path + ": holds no laser scan to map");
  const std::size_t mirrored_steps = config.mirror_unsigned_reversing ? frontend::MirrorUnsignedReversing(&frames) : 0;
  const double read_s = SecondsSince(start);

  const auto mapping_start = Clock::now();
  MapProduct product;   // what DIR receives
  MapProduct filtered;  // --method fused: the filter's own result, for DIR/filter
  nlohmann::json filter_report;
  nlohmann::json backend_report;
  std::string graph_g2o;
  std::size_t refined_scans = 0;
  {
    ProgressBar bar("mapping");
    if (options.method == "odometry") {
      product.result = mapping::MapByDeadReckoning(frames, config.grid, config.insertion,
                                                   [&](std::size_t done, std::size_t total) { bar.Update(done, total); });
    } else {
      mapping::RbpfOptions rbpf_options = config.rbpf;
      rbpf_options.use_context = options.method != "rbpf";
      rbpf_options.grid = config.grid;
      rbpf_options.insertion = config.insertion;
      rbpf_options.seed = options.seed;
      rbpf_options.threads = options.threads;
      mapping::Rbpf filter(rbpf_options);
      for (std::size_t i = 0; i < frames.size(); ++i) {
        filter.ProcessFrame(frames[i]);
        bar.Update(i + 1, frames.size());
      }
      product.result = filter.Result();
      mapping::ScanRefinementOptions refinement = config.refinement;
      refinement.threads = options.threads;
      const auto refinement_start = Clock::now();
      if (config.smooth_refinement && refinement.enabled) {
        backend::SmoothRefinementOptions smooth = config.fused_map.refinement;
        smooth.enabled = true;  // fused_map.align_scans is the fused map's switch, not the filter's
        smooth.threads = options.threads;
        refined_scans = backend::RefineScansOnMap(frames, product.result.grid, config.rbpf.matcher, smooth,
                                                  &product.result.trajectory);
      } else {
        refined_scans = mapping::RefineScansOnFinalMap(frames, filter.matcher(), refinement, &product.result);
      }
      const double refinement_s = SecondsSince(refinement_start);
      product.landmarks = filter.BestParticle().context->landmarks();
      product.has_context = rbpf_options.use_context;
      filter_report = FilterReportJson(filter.updates(), rbpf_options.particles);
      filter_report["tracking_time_s"] = filter.tracking_seconds();
      filter_report["refinement_time_s"] = refinement_s;
      if (options.method == "fused") {
        const auto backend_start = Clock::now();
        backend::FusionOptions fusion_options = config.backend;
        fusion_options.context_noise = config.rbpf.context.noise;
        fusion_options.threads = options.threads;
        fusion_options.solver.robust_loss = RobustLossNamed(config.robust_loss);
        auto fused = backend::FuseFilterResult(frames, product.result.trajectory, filter.matcher(), config.grid,
                                               config.insertion, fusion_options);
        if (!fused) return Fail(fused.error().ToString());
        filtered = std::move(product);
        backend::FusedMapOptions fused_map_options = config.fused_map;
        fused_map_options.refinement.threads = options.threads;
        backend::FusedMapReport fused_map_report;
        const auto fused_map_start = Clock::now();
        // The filter's map frame is where its first frame's odometry put the robot.
        product = MapProduct{backend::BuildFusedMap(frames, fused.value().trajectory, fused.value().keyframe_frames,
                                                    config.grid, config.insertion, config.rbpf.matcher,
                                                    fused_map_options, frames.front().odometry.pose, &fused_map_report),
                             MovedLandmarks(fused.value().landmarks, fused_map_report.moved_by), true};
        const double fused_map_s = SecondsSince(fused_map_start);
        graph_g2o = backend::FormatG2o(fused.value().graph);
        backend_report = BackendReportJson(fused.value(), SecondsSince(backend_start));
        backend_report["aligned_scans"] = fused_map_report.aligned_scans;
        backend_report["anchored_to_start"] = fused_map_report.anchored;
        backend_report["moved_by"] = {{"x_m", fused_map_report.moved_by.x_m},
                                      {"y_m", fused_map_report.moved_by.y_m},
                                      {"theta_rad", fused_map_report.moved_by.theta_rad}};
        backend_report["seconds"]["fused_map"] = fused_map_s;
      }
    }
  }
  const double mapping_s = SecondsSince(mapping_start);

  const auto output_start = Clock::now();
  const std::string title = std::filesystem::path(options.log_path).filename().string();
  const mapping::GridImage image = mapping::RenderGridImage(product.result.grid, config.map_image);
  std::vector<std::pair<std::string, std::string>> files = ProductFiles(product, image, config, options.method, title, "");
  if (!graph_g2o.empty()) {
    files.emplace_back("graph.g2o", graph_g2o);
    const mapping::GridImage filter_image = mapping::RenderGridImage(filtered.result.grid, config.map_image);
    for (auto& file : ProductFiles(filtered, filter_image, config, "filter", title, "filter/")) files.push_back(file);
    files.emplace_back("cross_check.png",
                       mapping::RenderMapPng(image,
                                             {{Poses(filtered.result.trajectory), {230, 120, 20}, "filter"},
                                              {Poses(product.result.trajectory), {30, 100, 220}, "fused"}},
                                             {}, title + ": filter vs fused"));
  }

  nlohmann::json report = {
      {"input", options.log_path},
      {"method", options.method},
      {"seed", options.seed},
      {"threads", options.threads},
      {"scans", frames.size()},
      {"odometry_steps_mirrored", mirrored_steps},
      {"log_duration_s", frames.back().timestamp_s - frames.front().timestamp_s},
      {"log", LogReportJson(log_report)},
      {"map", {{"width", image.width}, {"height", image.height}, {"resolution_m", image.resolution_m},
               {"origin_m", {image.origin_m.x(), image.origin_m.y()}}}},
      {"config", MapConfigToJson(config)},
  };
  if (!filter_report.is_null()) {
    filter_report["refined_scans"] = refined_scans;
    report["filter"] = filter_report;
  }
  if (!backend_report.is_null()) report["backend"] = backend_report;

  std::error_code ec;
  std::filesystem::create_directories(options.output_dir, ec);
  if (!ec && !graph_g2o.empty()) std::filesystem::create_directories(std::filesystem::path(options.output_dir) / "filter", ec);
  if (ec) return Fail(options.output_dir + ": cannot create folder: " + ec.message());
  const std::filesystem::path dir(options.output_dir);
  for (const auto& [name, content] : files) {
    auto written = frontend::WriteFileAtomically((dir / name).string(), content);
    if (!written) return Fail(written.error().ToString());
  }
  // The report goes last, so a folder with a report.json is a complete run.
  report["wall_time_s"] = {{"read", read_s}, {"mapping", mapping_s},
                           {"output", SecondsSince(output_start)}, {"total", SecondsSince(start)}};
  report["peak_memory_mb"] = PeakMemoryMb();
  auto written = frontend::WriteFileAtomically((dir / "report.json").string(), report.dump(2) + "\n");
  if (!written) return Fail(written.error().ToString());
  std::cerr << "contextslam map: " << frames.size() << " scans -> " << options.output_dir << " ("
            << image.width << "x" << image.height << " cells, " << SecondsSince(start) << " s)\n";
  return 0;
}

}  // namespace contextslam::apps
