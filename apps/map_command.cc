#include "apps/map_command.h"

#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <utility>

#include <nlohmann/json.hpp>

#include "apps/progress_bar.h"
#include "backend/g2o_io.h"
#include "frontend/file_io.h"
#include "frontend/legs/default_model.h"
#include "frontend/trajectory_io.h"
#include "mapping/grid_image.h"
#include "mapping/map_picture.h"
#include "pipeline/log_frames.h"
#include "pipeline/method.h"
#include "pipeline/run_limits.h"
#include "pipeline/session_report.h"
#include "pipeline/slam_config.h"
#include "pipeline/slam_session.h"

namespace contextslam::apps {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double PeakMemoryMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

int Fail(const std::string& reason) {
  std::cerr << "contextslam map: " << reason << "\n";
  return 1;
}

frontend::Result<pipeline::SlamConfig> EffectiveConfig(const MapCommandOptions& options) {
  pipeline::SlamConfig config;
  if (!options.config_path.empty()) {
    auto loaded = pipeline::LoadSlamConfig(options.config_path, config);
    if (!loaded) return loaded.error();
    config = loaded.value();
  }
  if (options.skip_bad_lines) config.log.skip_bad_lines = true;
  if (options.file_order) config.log.file_order = true;
  if (options.strict) config.log.strict = true;
  if (options.reorder_window_s) config.log.reorder_window_s = *options.reorder_window_s;
  if (options.max_range_m) config.log.laser.max_range_m = *options.max_range_m;
  if (options.resolution_m) config.grid.resolution_m = *options.resolution_m;
  if (const std::string invalid = config.Validate(); !invalid.empty()) {
    return frontend::InputError{"command line", 0, invalid};
  }
  return config;
}

std::vector<frontend::Pose2> Poses(const std::vector<frontend::StampedPose>& trajectory) {
  std::vector<frontend::Pose2> poses;
  poses.reserve(trajectory.size());
  for (const auto& p : trajectory) poses.push_back(p.pose);
  return poses;
}

// The poses in time order, those of equal stamps in frame order. Frames follow each sensor's
// file order, whose stamps may step back (see frontend::CarmenReadOptions); a TUM file is read
// as a time series.
std::vector<frontend::StampedPose> SortedByTime(std::vector<frontend::StampedPose> trajectory) {
  std::stable_sort(trajectory.begin(), trajectory.end(),
                   [](const auto& a, const auto& b) { return a.timestamp_s < b.timestamp_s; });
  return trajectory;
}

using Files = std::vector<std::pair<std::string, std::string>>;

// map.pgm, map.yaml, trajectory.tum, map.png and (with context) context.json of 'product',
// named under 'prefix'.
Files ProductFiles(const pipeline::MapProduct& product, const mapping::GridImage& image,
                   const pipeline::SlamConfig& config, const std::string& label, const std::string& title,
                   const std::string& prefix) {
  std::vector<mapping::PictureLandmark> marks;
  for (const auto& l : product.landmarks) marks.push_back({l.mean_m, l.text});
  Files files = {
      {prefix + "map.pgm", mapping::FormatPgm(image)},
      {prefix + "map.yaml", mapping::FormatMapYaml(image, "map.pgm", config.map_image)},
      {prefix + "trajectory.tum", frontend::FormatTum(SortedByTime(product.trajectory))},
      {prefix + "map.png",
       mapping::RenderMapPng(image, {{Poses(product.trajectory), {30, 100, 220}, label}}, marks, title)},
  };
  if (product.has_context) {
    files.emplace_back(prefix + "context.json", pipeline::ContextMapJson(product.landmarks).dump(2) + "\n");
  }
  return files;
}

// Every file of DIR but report.json, from the product and the images of its maps ('filter_image'
// of product.filter, when there is one).
Files OutputFiles(const pipeline::SessionProduct& product, const mapping::GridImage& image,
                  const mapping::GridImage& filter_image, const pipeline::SlamConfig& config, const std::string& method,
                  const std::string& title) {
  Files files = ProductFiles(product.map, image, config, method, title, "");
  if (!product.filter) return files;
  files.emplace_back("graph.g2o", backend::FormatG2o(*product.graph));
  for (auto& file : ProductFiles(*product.filter, filter_image, config, "filter", title, "filter/")) {
    files.push_back(file);
  }
  files.emplace_back("cross_check.png",
                     mapping::RenderMapPng(image,
                                           {{Poses(product.filter->trajectory), {230, 120, 20}, "filter"},
                                            {Poses(product.map.trajectory), {30, 100, 220}, "fused"}},
                                           {}, title + ": filter vs fused"));
  return files;
}

// What a run may leave in its folder: removed before a run writes there, so that a folder never
// mixes two runs' files (an rbpf run over a fused one would leave filter/ and graph.g2o).
constexpr const char* kRunFiles[] = {"report.json",  "map.pgm",   "map.yaml",        "trajectory.tum", "map.png",
                                     "context.json", "graph.g2o", "cross_check.png", "filter"};

// Writes 'files' under 'dir' (each to a temporary name, then renamed), after removing what an
// earlier run left there, report.json first; the caller writes report.json last, so a folder
// with a report.json is one complete run.
std::optional<std::string> WriteOutputs(const std::filesystem::path& dir, const Files& files, bool has_filter_dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return dir.string() + ": cannot create folder: " + ec.message();
  for (const char* name : kRunFiles) {
    std::filesystem::remove_all(dir / name, ec);
    if (ec) return (dir / name).string() + ": cannot remove the earlier run's file: " + ec.message();
  }
  if (has_filter_dir) std::filesystem::create_directories(dir / "filter", ec);
  if (ec) return dir.string() + ": cannot create folder: " + ec.message();
  for (const auto& [name, content] : files) {
    auto written = frontend::WriteFileAtomically((dir / name).string(), content);
    if (!written) return written.error().ToString();
  }
  return std::nullopt;
}

}  // namespace

void AddBagTopicOptions(CLI::App& command, frontend::BagTopicOptions* topics) {
  command.add_option("--scan-topic", topics->scan_topic,
                     "ROS bag: sensor_msgs/LaserScan topic (default: the only one)");
  command.add_option("--odom-topic", topics->odom_topic,
                     "ROS bag: nav_msgs/Odometry topic (default: the only one; none: /tf from --odom-frame)");
  command.add_option("--odom-frame", topics->odom_frame, "ROS bag: odometry frame in /tf")->capture_default_str();
  command.add_option("--base-frame", topics->base_frame, "ROS bag: robot frame in /tf")->capture_default_str();
  command.add_option("--context-topic", topics->context_topic,
                     "ROS bag: std_msgs/String topic of CONTEXT payloads (default: /context if present)");
}

CLI::App* AddMapCommand(CLI::App& app, MapCommandOptions* o) {
  CLI::App* map = app.add_subcommand("map", "Build a map from a CARMEN log (plain or .gz) or a ROS 1 bag");
  map->add_option("LOG", o->log_path, "CARMEN log or ROS 1 bag (told apart by content)")->check(CLI::ExistingFile);
  map->add_option("-o,--output", o->output_dir, "Output folder (created if needed)");
  map->add_option("--config", o->config_path, "YAML configuration (see --print-config)")->check(CLI::ExistingFile);
  map->add_option("--method", o->method, "Mapping method")
      ->check(CLI::IsMember(pipeline::MethodNames()))
      ->capture_default_str();
  map->add_option("--threads", o->threads, "Worker threads")->check(CLI::PositiveNumber)->capture_default_str();
  map->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  map->add_flag("--online-graph", o->online_graph,
                "--method fused: also run the pose graph while mapping, as a robot would (report.json: online)");
  map->add_flag("--print-config", o->print_config, "Print the effective configuration as YAML and exit");
  map->add_flag("--skip-bad-lines", o->skip_bad_lines,
                "Skip bad log lines (listed in report.json) instead of stopping");
  map->add_flag("--file-order", o->file_order, "Keep the file's message order (no time reordering)");
  map->add_flag("--strict", o->strict, "Treat any backward timestamp step as a bad line");
  map->add_option("--reorder-window", o->reorder_window_s, "Reorder window in seconds (log.reorder_window_s)");
  map->add_option("--max-range", o->max_range_m,
                  "Ranges at or beyond this are no-returns, metres, whatever the log says (log.laser.max_range_m)");
  map->add_option("--resolution", o->resolution_m, "Grid cell size in metres (grid.resolution_m)");
  AddBagTopicOptions(*map, &o->bag);
  return map;
}

int RunMapCommand(const MapCommandOptions& options) {
  const auto start = Clock::now();
  auto config = EffectiveConfig(options);
  if (!config) return Fail(config.error().ToString());
  if (options.print_config) {
    std::cout << pipeline::SlamConfigToYaml(config.value());
    return 0;
  }
  const std::optional<pipeline::Method> method = pipeline::ParseMethod(options.method);
  if (!method) return Fail("unknown method '" + options.method + "'");
  if (options.log_path.empty()) return Fail("LOG is required (see --help)");
  if (config.value().legs.enabled) {  // a bad model stops the run before the log is read
    auto model = frontend::legs::LoadLegModel(config.value().legs.model);
    if (!model) return Fail(model.error().ToString());
  }
  if (options.output_dir.empty()) return Fail("-o DIR is required (see --help)");
  if (options.threads > config.value().limits.max_threads) {
    return Fail("--threads " + std::to_string(options.threads) + " is beyond limits.max_threads (" +
                std::to_string(config.value().limits.max_threads) + ")");
  }
  // Before the run, not after it: an output folder that cannot be written is found at once.
  if (auto unwritable = frontend::PrepareOutputFolder(options.output_dir)) return Fail(unwritable->ToString());

  frontend::CarmenReadReport log_report;
  auto frames = pipeline::ReadLogFrames(options.log_path, config.value().log, &log_report, options.bag);
  if (!frames) return Fail(frames.error().ToString());
  if (auto too_large = pipeline::CheckMapSize(options.log_path, frames.value(), config.value().grid.resolution_m,
                                              config.value().insertion.max_usable_range_m, config.value().limits)) {
    return Fail(too_large->ToString());
  }
  const double read_s = SecondsSince(start);

  const auto mapping_start = Clock::now();
  pipeline::SessionOptions session_options;
  session_options.method = *method;
  session_options.threads = options.threads;
  session_options.seed = options.seed;
  session_options.config = config.value();
  session_options.online_graph = options.online_graph;
  auto product = [&] {
    // The session goes when it is finished: its filter shares the grid tiles of the products,
    // which the pictures below free as soon as each is drawn.
    pipeline::SlamSession session(session_options);
    ProgressBar bar("mapping");
    const std::size_t total = frames.value().size();
    for (std::size_t i = 0; i < total; ++i) {
      session.AddFrame(std::move(frames.value()[i]));
      bar.Update(i + 1, total);
    }
    return session.Finish();
  }();
  if (!product) return Fail(product.error().ToString());
  const double mapping_s = SecondsSince(mapping_start);

  const auto output_start = Clock::now();
  pipeline::SessionProduct& p = product.value();
  const std::string title = std::filesystem::path(options.log_path).filename().string();
  // Each grid is freed, and its memory handed back, as soon as it is drawn, before the next is
  // drawn and the files are made: a building's two grids are hundreds of MB, its pictures tens.
  auto draw_and_free = [&](mapping::OccupancyGrid& grid) {
    mapping::GridImage drawn = mapping::RenderGridImage(grid, config.value().map_image);
    grid = mapping::OccupancyGrid();
    malloc_trim(0);
    return drawn;
  };
  const mapping::GridImage filter_image = p.filter ? draw_and_free(p.filter->grid) : mapping::GridImage{};
  const mapping::GridImage image = draw_and_free(p.map.grid);
  const Files files = OutputFiles(p, image, filter_image, config.value(), options.method, title);
  nlohmann::json report = {
      {"input", options.log_path},
      {"method", options.method},
      {"seed", options.seed},
      {"threads", options.threads},
      {"scans", p.frames},
      {"odometry_steps_mirrored", p.odometry_steps_mirrored},
      {"log_duration_s", p.log_duration_s},
      {"log", pipeline::LogReportJson(log_report)},
      {"map",
       {{"width", image.width},
        {"height", image.height},
        {"resolution_m", image.resolution_m},
        {"origin_m", {image.origin_m.x(), image.origin_m.y()}}}},
      {"config", pipeline::SlamConfigToJson(config.value())},
  };
  if (!p.filter_report.is_null()) report["filter"] = p.filter_report;
  if (!p.backend_report.is_null()) report["backend"] = p.backend_report;
  if (!p.online_report.is_null()) report["online"] = p.online_report;
  const std::filesystem::path dir(options.output_dir);
  if (auto failed = WriteOutputs(dir, files, p.filter.has_value())) return Fail(*failed);
  report["wall_time_s"] = {
      {"read", read_s}, {"mapping", mapping_s}, {"output", SecondsSince(output_start)}, {"total", SecondsSince(start)}};
  report["peak_memory_mb"] = PeakMemoryMb();
  auto written = frontend::WriteFileAtomically((dir / "report.json").string(), report.dump(2) + "\n");
  if (!written) return Fail(written.error().ToString());
  std::cerr << "contextslam map: " << p.frames << " scans -> " << options.output_dir << " (" << image.width << "x"
            << image.height << " cells, " << SecondsSince(start) << " s)\n";
  return 0;
}

}  // namespace contextslam::apps
