#include "eval/search_table.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "eval/search_picture.h"
#include "eval/search_run.h"
#include "eval/statistics.h"
#include "eval/world_loader.h"
#include "eval/yaml_reader.h"
#include "frontend/carmen_log_writer.h"
#include "frontend/file_io.h"

namespace contextslam::eval {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> Texts(const YAML::Node& node, const std::string& name) {
  const YAML::Node list = ListNode(node, name);
  std::vector<std::string> texts;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsScalar()) Fail(list[i], Indexed(name, i) + " must be a text");
    texts.push_back(list[i].as<std::string>());
  }
  return texts;
}

SearchTableSpec ReadTable(const YAML::Node& root, const std::string& file, const fs::path& base) {
  const MapReader map(root, "",
                      {"world", "people_world", "catalog", "products", "combinations", "trials", "people",
                       "people_trials", "strategies", "max_time"});
  SearchTableSpec spec;
  spec.file = file;
  const auto path = [&](const std::string& key) { return (base / map.Text(key)).lexically_normal().string(); };
  spec.world_path = path("world");
  if (map.Has("people_world")) spec.people_world_path = path("people_world");
  spec.catalog_path = path("catalog");
  spec.products = Texts(map.Node("products"), "products");
  if (spec.products.empty()) Fail(map.Node("products"), "products names no product");
  if (map.Has("combinations")) {
    const YAML::Node sizes = ListNode(map.Node("combinations"), "combinations");
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      const double size = MapReader::AsNumber(sizes[i], Indexed("combinations", i));
      if (size < 1 || size > static_cast<double>(spec.products.size()) || size != std::floor(size)) {
        Fail(sizes[i], Indexed("combinations", i) + " must be a whole number from 1 to the number of products");
      }
      spec.combination_sizes.push_back(static_cast<int>(size));
    }
  } else {
    spec.combination_sizes = {static_cast<int>(spec.products.size())};
  }
  spec.trials = map.Integer("trials", 1, 1, 1000);
  spec.people = map.Integer("people", 0, 0, 1000);
  if (map.Has("people_trials")) {
    const std::string which = map.Text("people_trials");
    if (which == "none") {
      spec.people_trials = SearchTableSpec::PeopleTrials::kNone;
    } else if (which == "half") {
      spec.people_trials = SearchTableSpec::PeopleTrials::kHalf;
    } else if (which == "all") {
      spec.people_trials = SearchTableSpec::PeopleTrials::kAll;
    } else {
      Fail(map.Node("people_trials"), "people_trials must be none, half or all");
    }
  }
  if (map.Has("strategies")) spec.strategies = Texts(map.Node("strategies"), "strategies");
  for (const std::string& s : spec.strategies) {
    if (!search::ParseSearchStrategy(s))
      Fail(map.Node("strategies"), "unknown strategy '" + s + "' (context, nearest-aisle, explore-all)");
  }
  spec.max_time_s = map.Positive("max_time", 1800.0);
  return spec;
}

// The combinations of 'size' of 'items', in lexicographic order of their indices.
std::vector<std::vector<std::string>> Combinations(const std::vector<std::string>& items, int size) {
  std::vector<std::vector<std::string>> all;
  std::vector<int> index(size);
  for (int i = 0; i < size; ++i) index[i] = i;
  const int n = static_cast<int>(items.size());
  while (true) {
    std::vector<std::string> combination;
    for (int i : index) combination.push_back(items[i]);
    all.push_back(combination);
    int k = size - 1;
    while (k >= 0 && index[k] == n - size + k) --k;
    if (k < 0) break;
    ++index[k];
    for (int j = k + 1; j < size; ++j) index[j] = index[j - 1] + 1;
  }
  return all;
}

std::string SearchJsonPath(const std::string& dir, const SearchTrial& trial) {
  return (fs::path(dir) / "trials" / trial.key / "search.json").string();
}

void RunTrial(const SearchTableSpec& spec, const SearchTrial& trial, const std::string& dir,
              const std::function<void(const std::string&)>& fail);

// The child process of one trial: runs it and writes its folder; exits 0 when written.
[[noreturn]] void RunTrialProcess(const SearchTableSpec& spec, const SearchTrial& trial, const std::string& dir) {
  const auto fail = [&](const std::string& reason) {
    std::fprintf(stderr, "contextslam search-table: %s: %s\n", trial.key.c_str(), reason.c_str());
    std::fflush(nullptr);
    _exit(1);
  };
  try {
    RunTrial(spec, trial, dir, fail);
  } catch (const std::exception& e) {
    fail(std::string("stopped by an exception: ") + e.what());
  }
  std::fflush(nullptr);
  _exit(0);
}

void RunTrial(const SearchTableSpec& spec, const SearchTrial& trial, const std::string& dir,
              const std::function<void(const std::string&)>& fail) {
  const std::string world_path =
      trial.people > 0 && !spec.people_world_path.empty() ? spec.people_world_path : spec.world_path;
  auto world = LoadWorld(world_path);
  if (!world) fail(world.error().ToString());
  auto catalog = search::LoadProductCatalog(spec.catalog_path);
  if (!catalog) fail(catalog.error().ToString());
  SearchRunOptions options =
      DefaultSearchOptions(world.value(), *search::ParseSearchStrategy(trial.strategy), trial.seed, trial.people);
  options.max_time_s = spec.max_time_s;
  const SearchRun run = RunSearch(world.value(), catalog.value(), trial.products, options);
  const fs::path folder = fs::path(dir) / "trials" / trial.key;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) fail(folder.string() + ": cannot create the folder: " + ec.message());
  auto log = frontend::WriteCarmenLog((folder / "search.clf.gz").string(), run.log);
  if (!log) fail(log.error().ToString());
  auto picture = frontend::WriteFileAtomically(
      (folder / "search.png").string(),
      EncodeSearchPicture(SearchPicture(run, run.map.grid, run.map.landmarks, run.driven)));
  if (!picture) fail(picture.error().ToString());
  nlohmann::json json = SearchRunJson(run, world.value().name, trial.strategy, trial.seed);
  json["combination"] = trial.combination;
  json["trial"] = trial.trial;
  auto written = frontend::WriteFileAtomically(SearchJsonPath(dir, trial), json.dump(2) + "\n");
  if (!written) fail(written.error().ToString());
}

std::string Fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string MeanSd(const std::vector<double>& values, int digits) {
  if (values.empty()) return "–";
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double variance = 0.0;
  for (double v : values) variance += (v - mean) * (v - mean);
  const double sd = values.size() > 1 ? std::sqrt(variance / static_cast<double>(values.size() - 1)) : 0.0;
  return Fixed(mean, digits) + " ± " + Fixed(sd, digits);
}

}  // namespace

frontend::Result<SearchTableSpec> LoadSearchTable(const std::string& path) {
  auto text = frontend::ReadWholeFile(path);
  if (!text) return text.error();
  const fs::path base = fs::path(path).parent_path();
  return ParseYaml<SearchTableSpec>(text.value(), path, "a search table",
                                    [&](const YAML::Node& root) { return ReadTable(root, path, base); });
}

std::vector<SearchTrial> ExpandSearchTrials(const SearchTableSpec& spec) {
  std::vector<std::vector<std::string>> combinations;
  for (int size : spec.combination_sizes) {
    for (auto& c : Combinations(spec.products, size)) combinations.push_back(std::move(c));
  }
  std::vector<SearchTrial> trials;
  for (const std::string& strategy : spec.strategies) {
    int with_people = 0;
    for (std::size_t c = 0; c < combinations.size(); ++c) {
      for (int t = 0; t < spec.trials; ++t) {
        SearchTrial trial;
        trial.strategy = strategy;
        trial.products = combinations[c];
        trial.combination = static_cast<int>(c) + 1;
        trial.trial = t + 1;
        trial.seed = static_cast<std::uint64_t>(c * spec.trials + t);
        const bool people =
            spec.people > 0 &&
            (spec.people_trials == SearchTableSpec::PeopleTrials::kAll ||
             (spec.people_trials == SearchTableSpec::PeopleTrials::kHalf && t >= spec.trials - spec.trials / 2));
        trial.people = people ? 1 + (with_people++ % spec.people) : 0;
        char key[64];
        std::snprintf(key, sizeof key, "%s-%02d-%d", strategy.c_str(), trial.combination, trial.trial);
        trial.key = key;
        trials.push_back(trial);
      }
    }
  }
  return trials;
}

frontend::Result<int> RunSearchTable(const SearchTableSpec& spec, const std::string& dir, int jobs,
                                     const std::function<void(int done, int total)>& progress) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "trials", ec);
  if (ec) return frontend::InputError{dir, 0, "cannot create the folder: " + ec.message()};
  // What every trial needs, checked once here rather than failing in each child.
  for (const std::string& path : {spec.world_path, spec.people_world_path}) {
    if (path.empty()) continue;
    auto world = LoadWorld(path);
    if (!world) return world.error();
  }
  auto catalog = search::LoadProductCatalog(spec.catalog_path);
  if (!catalog) return catalog.error();
  const std::vector<std::string> unknown = search::UnknownProducts(catalog.value(), spec.products);
  if (!unknown.empty()) {
    return frontend::InputError{spec.file, 0,
                                "product '" + unknown.front() + "' is not in the catalog " + spec.catalog_path};
  }
  const std::vector<SearchTrial> trials = ExpandSearchTrials(spec);
  std::vector<const SearchTrial*> todo;
  for (const SearchTrial& trial : trials) {
    if (!fs::exists(SearchJsonPath(dir, trial), ec)) todo.push_back(&trial);
  }
  int done = static_cast<int>(trials.size() - todo.size());
  int failed = 0;
  const int total = static_cast<int>(trials.size());
  if (progress) progress(done, total);
  std::map<pid_t, const SearchTrial*> running;
  std::size_t next = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < std::max(1, jobs)) {
      const SearchTrial* trial = todo[next++];
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) return frontend::InputError{dir, 0, std::string("cannot start a trial process: ") + strerror(errno)};
      if (pid == 0) RunTrialProcess(spec, *trial, dir);
      running[pid] = trial;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      return frontend::InputError{dir, 0, std::string("lost the trial processes: ") + strerror(errno)};
    }
    if (running.erase(pid) == 0) continue;
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) ++failed;
    if (progress) progress(++done, total);
  }
  return failed;
}

frontend::Result<std::string> SearchTableMarkdown(const SearchTableSpec& spec, const std::string& dir) {
  const std::vector<SearchTrial> trials = ExpandSearchTrials(spec);
  std::ostringstream md;
  struct Totals {
    std::vector<double> attempts, attempts_people, time_per_product, time_per_product_people, searches, total_time;
    std::vector<double> cycle_median_ms, cycle_p99_ms, speedup;
    int found = 0, wanted = 0, collisions = 0, missing = 0, unfinished = 0;
  };
  std::map<std::string, Totals> totals;
  for (const std::string& strategy : spec.strategies) {
    md << "### " << strategy << "\n\n| trial | people |";
    for (const std::string& p : spec.products) md << " " << p << " |";
    md << " time (s) |\n|---|---|";
    for (std::size_t i = 0; i < spec.products.size(); ++i) md << "---|";
    md << "---|\n";
    Totals& sum = totals[strategy];
    for (const SearchTrial& trial : trials) {
      if (trial.strategy != strategy) continue;
      md << "| " << trial.combination << "." << trial.trial << " | " << trial.people << " |";
      auto text = frontend::ReadWholeFile(SearchJsonPath(dir, trial));
      if (!text) {
        ++sum.missing;
        for (std::size_t i = 0; i <= spec.products.size(); ++i) md << " (not run) |";
        md << "\n";
        continue;
      }
      const nlohmann::json run = nlohmann::json::parse(text.value(), nullptr, false);
      if (run.is_discarded()) return frontend::InputError{SearchJsonPath(dir, trial), 0, "not valid JSON"};
      try {
        std::map<std::string, nlohmann::json> by_name;
        for (const auto& p : run.at("products")) by_name[p.at("name").get<std::string>()] = p;
        for (const std::string& name : spec.products) {
          const auto it = by_name.find(name);
          if (it == by_name.end()) {
            md << " |";
            continue;
          }
          const nlohmann::json& p = it->second;
          const bool found = p.at("found").get<bool>();
          const int attempts = p.at("attempts").get<int>();
          ++sum.wanted;
          if (found) {
            ++sum.found;
            (trial.people > 0 ? sum.attempts_people : sum.attempts).push_back(attempts);
          }
          md << " " << (found ? std::to_string(attempts) : "not found") << " |";
        }
        const double time_s = run.at("time_s").get<double>();
        const double per_product = time_s / static_cast<double>(trial.products.size());
        (trial.people > 0 ? sum.time_per_product_people : sum.time_per_product).push_back(per_product);
        sum.searches.push_back(run.at("aisle_searches").get<double>());
        sum.total_time.push_back(time_s);
        sum.collisions += run.at("collisions").get<int>();
        if (run.contains("compute_per_cycle_ms")) {
          sum.cycle_median_ms.push_back(run.at("compute_per_cycle_ms").at("median").get<double>());
          sum.cycle_p99_ms.push_back(run.at("compute_per_cycle_ms").at("p99").get<double>());
          if (run.at("wall_s").get<double>() > 0.0) sum.speedup.push_back(time_s / run.at("wall_s").get<double>());
        }
        const bool finished = run.value("finished", true);
        if (!finished) ++sum.unfinished;
        md << " " << Fixed(time_s, 1) << (finished ? "" : " (out of time)") << " |\n";
      } catch (const nlohmann::json::exception& e) {
        return frontend::InputError{SearchJsonPath(dir, trial), 0, std::string("not a search result: ") + e.what()};
      }
    }
    md << "\nFound " << sum.found << " of " << sum.wanted << " products; collisions " << sum.collisions
       << "; searches per product found " << MeanSd(sum.attempts, 2) << " without people, "
       << MeanSd(sum.attempts_people, 2) << " with; time per product (s) " << MeanSd(sum.time_per_product, 1)
       << " without people, " << MeanSd(sum.time_per_product_people, 1) << " with";
    if (!sum.cycle_median_ms.empty()) {
      md << "; compute per cycle, per trial: median " << MeanSd(sum.cycle_median_ms, 2) << " ms, 99th percentile "
         << MeanSd(sum.cycle_p99_ms, 1) << " ms; " << MeanSd(sum.speedup, 0) << "x faster than robot time";
    }
    if (sum.unfinished > 0) md << "; " << sum.unfinished << " trials out of time";
    if (sum.missing > 0) md << "; " << sum.missing << " trials not run";
    md << ".\n\n";
  }
  if (spec.strategies.size() > 1) {
    md << "| strategy | found | aisle searches per trial | time per trial (s) | collisions |\n|---|---|---|---|---|\n";
    for (const std::string& strategy : spec.strategies) {
      const Totals& sum = totals[strategy];
      md << "| " << strategy << " | " << sum.found << "/" << sum.wanted << " | " << MeanSd(sum.searches, 2) << " | "
         << MeanSd(sum.total_time, 1) << " | " << sum.collisions << " |\n";
    }
  }
  return md.str();
}

}  // namespace contextslam::eval
