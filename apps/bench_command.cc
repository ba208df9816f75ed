#include "apps/bench_command.h"

#include <stdlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/map_command.h"
#include "apps/online_bench.h"
#include "frontend/file_io.h"
#include "pipeline/method.h"
#include "pipeline/slam_config.h"

namespace contextslam::apps {
namespace {

int Fail(const std::string& reason) {
  std::cerr << "contextslam bench: " << reason << "\n";
  return 1;
}

// A fresh folder under the system's temporary directory, removed with its content at the end.
class ScratchDir {
 public:
  ScratchDir() {
    std::error_code ec;
    std::string pattern = (std::filesystem::temp_directory_path(ec) / "contextslam-bench-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~ScratchDir() {
    if (path_.empty()) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  bool ok() const { return !path_.empty(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The median of 'values' (mean of the two middle ones for an even count); 0 when empty.
double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// What one run's report.json says.
struct RunFigures {
  std::size_t scans = 0;
  double log_duration_s = 0.0;
  double wall_time_s = 0.0;  // the whole run: reading, mapping, output
  double mapping_time_s = 0.0;
  double peak_memory_mb = 0.0;
  bool has_filter = false;
  std::size_t updates = 0;
  double update_median_s = 0.0;
  double update_p95_s = 0.0;
  double updates_total_s = 0.0;  // these three are parts of mapping_time_s
  double tracking_s = 0.0;
  double refinement_s = 0.0;
  bool has_backend = false;
  double backend_s = 0.0;  // graph and fused map, part of mapping_time_s
};

frontend::Result<RunFigures> ReadRunReport(const std::string& path) {
  auto text = frontend::ReadWholeFile(path);
  if (!text) return text.error();
  try {
    const nlohmann::json report = nlohmann::json::parse(text.value());
    RunFigures f;
    f.scans = report.at("scans").get<std::size_t>();
    f.log_duration_s = report.at("log_duration_s").get<double>();
    f.wall_time_s = report.at("wall_time_s").at("total").get<double>();
    f.mapping_time_s = report.at("wall_time_s").at("mapping").get<double>();
    f.peak_memory_mb = report.at("peak_memory_mb").get<double>();
    if (report.contains("filter")) {
      const nlohmann::json& filter = report.at("filter");
      f.has_filter = true;
      f.updates = filter.at("updates").get<std::size_t>();
      f.update_median_s = filter.at("update_time_s").at("median").get<double>();
      f.update_p95_s = filter.at("update_time_s").at("p95").get<double>();
      f.updates_total_s = filter.at("update_time_s").at("total").get<double>();
      f.tracking_s = filter.at("tracking_time_s").get<double>();
      f.refinement_s = filter.at("refinement_time_s").get<double>();
    }
    if (report.contains("backend")) {
      f.has_backend = true;
      f.backend_s = report.at("backend").at("seconds").at("total").get<double>();
    }
    return f;
  } catch (const nlohmann::json::exception& e) {
    return frontend::InputError{path, 0, std::string("unexpected report: ") + e.what()};
  }
}

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void PrintRow(const std::string& label, const std::string& value) {
  char text[160];
  std::snprintf(text, sizeof text, "%-40s %14s\n", label.c_str(), value.c_str());
  std::cout << text;
}

}  // namespace

CLI::App* AddBenchCommand(CLI::App& app, BenchCommandOptions* o) {
  CLI::App* bench = app.add_subcommand("bench", "Throughput and memory of a mapping run on a CARMEN log, as a table");
  bench->add_option("LOG", o->log_path, "CARMEN log file")->required()->check(CLI::ExistingFile);
  bench->add_option("--method", o->method, "Mapping method")
      ->check(CLI::IsMember(pipeline::MethodNames()))
      ->capture_default_str();
  bench->add_option("--particles", o->particles, "Number of particles (rbpf.particles)")->check(CLI::PositiveNumber);
  bench->add_option("--threads", o->threads, "Worker threads")->check(CLI::PositiveNumber)->capture_default_str();
  bench->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  bench->add_option("--repeat", o->repeat, "Runs; the wall time reported is their median")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  bench->add_flag("--online", o->online, "Feed the log frame by frame; time AddFrame and Snapshot");
  bench->add_option("--snapshot-hz", o->snapshot_hz, "--online: snapshots per second of log time")
      ->capture_default_str();
  bench->add_option("--online-trajectory", o->online_trajectory, "--online: write each frame's online pose here (TUM)");
  return bench;
}

int RunBenchCommand(const BenchCommandOptions& options) {
  if (options.online) return RunOnlineBench(options);
  if (options.repeat < 1) return Fail("--repeat must be at least 1");
  const ScratchDir scratch;
  if (!scratch.ok()) return Fail("cannot create a temporary folder");

  MapCommandOptions map;
  map.log_path = options.log_path;
  map.method = options.method;
  map.threads = options.threads;
  map.seed = options.seed;
  int particles = pipeline::SlamConfig{}.rbpf.particles;
  if (options.particles) {
    particles = *options.particles;
    map.config_path = (scratch.path() / "bench.yaml").string();
    auto written =
        frontend::WriteFileAtomically(map.config_path, "rbpf:\n  particles: " + std::to_string(particles) + "\n");
    if (!written) return Fail(written.error().ToString());
  }

  std::vector<RunFigures> runs;
  for (int k = 0; k < options.repeat; ++k) {
    map.output_dir = (scratch.path() / ("run-" + std::to_string(k))).string();
    // RunMapCommand's one-line summary names the scratch folder, which is about to go: keep
    // what it writes to std::cerr, and show it only when the run fails (it then holds the reason).
    std::ostringstream map_messages;
    std::streambuf* const cerr_buffer = std::cerr.rdbuf(map_messages.rdbuf());
    const int code = RunMapCommand(map);
    std::cerr.rdbuf(cerr_buffer);
    if (code != 0) {
      std::cerr << map_messages.str();
      return code;
    }
    auto figures = ReadRunReport(map.output_dir + "/report.json");
    if (!figures) return Fail(figures.error().ToString());
    runs.push_back(figures.value());
  }

  std::vector<double> wall_s, mapping_s, median_s, p95_s, backend_s, updates_s, tracking_s, refinement_s;
  // Runs share this process and its high-water mark, which a later run's heap, fragmented by
  // the earlier ones, can raise: the first run's peak is the one a single map run has.
  const double peak_mb = runs.front().peak_memory_mb;
  for (const RunFigures& f : runs) {
    wall_s.push_back(f.wall_time_s);
    mapping_s.push_back(f.mapping_time_s);
    median_s.push_back(f.update_median_s);
    p95_s.push_back(f.update_p95_s);
    backend_s.push_back(f.backend_s);
    updates_s.push_back(f.updates_total_s);
    tracking_s.push_back(f.tracking_s);
    refinement_s.push_back(f.refinement_s);
  }
  const RunFigures& first = runs.front();
  const double wall = Median(wall_s);

  std::cout << "contextslam bench: " << options.log_path << ", method " << options.method;
  if (options.method != "odometry") std::cout << ", " << particles << " particles";
  std::cout << ", " << options.threads << " thread(s), seed " << options.seed << ", " << options.repeat
            << (options.repeat == 1 ? " run\n" : " runs (median)\n");
  PrintRow("scans processed", std::to_string(first.scans));
  PrintRow("filter updates", first.has_filter ? std::to_string(first.updates) : "-");
  PrintRow("wall time (s)", Fixed(wall, 3));
  PrintRow("  of which mapping (s)", Fixed(Median(mapping_s), 3));
  if (first.has_filter) {
    PrintRow("    of which filter updates (s)", Fixed(Median(updates_s), 3));
    PrintRow("    of which between-update tracking (s)", Fixed(Median(tracking_s), 3));
    PrintRow("    of which final refinement (s)", Fixed(Median(refinement_s), 3));
  }
  if (first.has_backend) {
    const double backend = Median(backend_s);
    const double before = Median(mapping_s) - backend;
    PrintRow("    of which backend (s)", Fixed(backend, 3));
    PrintRow("    backend / rest of mapping (%)", before > 0.0 ? Fixed(100.0 * backend / before, 1) : "-");
  }
  PrintRow("time per update, median (ms)", first.has_filter ? Fixed(1e3 * Median(median_s), 3) : "-");
  PrintRow("time per update, 95th percentile (ms)", first.has_filter ? Fixed(1e3 * Median(p95_s), 3) : "-");
  PrintRow("log duration (s)", Fixed(first.log_duration_s, 1));
  PrintRow("real-time factor (log / wall time)", wall > 0.0 ? Fixed(first.log_duration_s / wall, 2) : "-");
  PrintRow("peak memory (MB)", Fixed(peak_mb, 1));
  return 0;
}

}  // namespace contextslam::apps
