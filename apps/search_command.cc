#include "apps/search_command.h"

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "eval/search_picture.h"
#include "eval/search_run.h"
#include "eval/tag_camera.h"
#include "eval/world_loader.h"
#include "frontend/carmen_log_writer.h"
#include "frontend/file_io.h"

namespace contextslam::apps {
namespace {

int Fail(const std::string& reason) {
  std::cerr << "contextslam search: " << reason << "\n";
  return 1;
}

std::vector<std::string> SplitNames(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    const auto first = name.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    names.push_back(name.substr(first, name.find_last_not_of(" \t") - first + 1));
  }
  return names;
}

}  // namespace

std::string DefaultCatalogPath(const std::string& world_path, const std::string& world_name) {
  std::string name = world_name;
  const std::string walkers = "-walkers";
  if (name.size() > walkers.size() && name.compare(name.size() - walkers.size(), walkers.size(), walkers) == 0) {
    name.resize(name.size() - walkers.size());
  }
  const std::filesystem::path folder = std::filesystem::path(world_path).parent_path();
  return (folder / ".." / "search" / (name + "-products.yaml")).lexically_normal().string();
}

CLI::App* AddSearchCommand(CLI::App& app, SearchCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "search", "Search a simulated store for products, closed loop: explore, read the signs, search aisles, go home");
  cmd->add_option("WORLD", o->world_path, "World file (YAML, version 1)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--products", o->products, "Products to find, comma-separated (names of the catalog)")->required();
  cmd->add_option("--catalog", o->catalog_path,
                  "Product catalog (YAML; default: the world folder's ../search/NAME-products.yaml)");
  cmd->add_option("--strategy", o->strategy, "context, nearest-aisle or explore-all")
      ->check(CLI::IsMember({"context", "nearest-aisle", "explore-all"}))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed (the world's noise and people, the robot's planner and filter)")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{4294967295}))
      ->capture_default_str();
  cmd->add_option("--people", o->people, "How many of the world's people walk (default: all)")
      ->check(CLI::Range(0, 10000));
  cmd->add_option("--max-time", o->max_time_s, "Robot time after which the search stops, seconds")
      ->check(CLI::Range(1.0, 86400.0))
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output_dir, "Folder for search.json, search.png and search.clf.gz")->required();
  cmd->add_option("--frames", o->frames_dir, "Folder for a PNG of the robot's map per second of robot time");
  cmd->add_flag("--tags-from-images", o->tags_from_images,
                "Read the product tags with the AprilTag detector from pictures of the tags in view");
  return cmd;
}

int RunSearchCommand(const SearchCommandOptions& options) {
  const std::optional<search::SearchStrategy> strategy = search::ParseSearchStrategy(options.strategy);
  if (!strategy) return Fail("unknown strategy '" + options.strategy + "'");
  auto world = eval::LoadWorld(options.world_path);
  if (!world) return Fail(world.error().ToString());
  const std::string catalog_path =
      options.catalog_path.empty() ? DefaultCatalogPath(options.world_path, world.value().name) : options.catalog_path;
  auto catalog = search::LoadProductCatalog(catalog_path);
  if (!catalog) return Fail(catalog.error().ToString());
  const std::vector<std::string> products = SplitNames(options.products);
  if (products.empty()) return Fail("--products names no product");
  const std::vector<std::string> unknown = search::UnknownProducts(catalog.value(), products);
  if (!unknown.empty()) return Fail(catalog_path + ": no product '" + unknown.front() + "' in the catalog");
  for (const std::string& dir : {options.output_dir, options.frames_dir}) {
    if (dir.empty()) continue;
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (auto problem = frontend::PrepareOutputFolder(dir)) return Fail(problem->ToString());
  }
  // An earlier run's result goes first: a folder with search.json holds one whole run.
  std::error_code removed;
  std::filesystem::remove(std::filesystem::path(options.output_dir) / "search.json", removed);

  eval::SearchRunOptions run_options =
      eval::DefaultSearchOptions(world.value(), *strategy, options.seed, options.people);
  run_options.max_time_s = options.max_time_s;
  const eval::TagCameraOptions camera;
  std::optional<frontend::perception::TagDetector> detector;
  std::uint64_t pictures = 0;
  if (options.tags_from_images) {
    detector.emplace(camera.detector);
    run_options.read_tags = [&](const eval::ClosedLoopWorld& sim, const std::vector<eval::ProductSighting>& in_view) {
      if (in_view.empty()) return std::vector<search::TagSighting>{};  // no picture needed
      const cv::Mat picture = eval::RenderShelfTags(sim.world().walls, sim.world().products, in_view, sim.true_pose(),
                                                    camera, options.seed * 1000003 + pictures++);
      return eval::ReadShelfTags(picture, *detector, camera);
    };
  }
  std::optional<std::string> frame_error;
  if (!options.frames_dir.empty()) {
    run_options.every_second = [&](double time_s, search::SearchRobot& robot, const eval::ClosedLoopWorld&) {
      if (frame_error) return;
      eval::SearchRun partial;
      partial.aisles = robot.aisles();
      partial.products = robot.products();
      partial.matched_texts = robot.MatchedTexts();
      const pipeline::SessionSnapshot snapshot = robot.session().Snapshot();
      char name[32];
      std::snprintf(name, sizeof name, "%06d.png", static_cast<int>(time_s + 0.5));
      const std::string path = (std::filesystem::path(options.frames_dir) / name).string();
      auto written = frontend::WriteFileAtomically(
          path,
          eval::EncodeSearchPicture(eval::SearchPicture(partial, snapshot.grid, snapshot.landmarks, robot.driven())));
      if (!written) frame_error = written.error().ToString();
    };
  }
  const eval::SearchRun run = eval::RunSearch(world.value(), catalog.value(), products, run_options);
  if (frame_error) return Fail(*frame_error);

  std::cout << eval::SearchRunText(run);
  const std::filesystem::path out(options.output_dir);
  auto log = frontend::WriteCarmenLog((out / "search.clf.gz").string(), run.log);
  if (!log) return Fail(log.error().ToString());
  auto picture = frontend::WriteFileAtomically(
      (out / "search.png").string(),
      eval::EncodeSearchPicture(eval::SearchPicture(run, run.map.grid, run.map.landmarks, run.driven)));
  if (!picture) return Fail(picture.error().ToString());
  // search.json last: a folder holding it holds a whole run.
  auto json = frontend::WriteFileAtomically(
      (out / "search.json").string(),
      eval::SearchRunJson(run, world.value().name, options.strategy, options.seed).dump(2) + "\n");
  if (!json) return Fail(json.error().ToString());
  return 0;
}

}  // namespace contextslam::apps
