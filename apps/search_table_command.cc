#include "apps/search_table_command.h"

#include <filesystem>
#include <iostream>

#include "eval/search_table.h"
#include "frontend/file_io.h"

namespace contextslam::apps {
namespace {

int Fail(const std::string& reason) {
  std::cerr << "contextslam search-table: " << reason << "\n";
  return 1;
}

}  // namespace

CLI::App* AddSearchTableCommand(CLI::App& app, SearchTableCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "search-table",
      "Run a table of product searches (the paper's Tables 1 and 2) and print it, strategy by strategy");
  cmd->add_option("TABLE", o->table_path, "Search table (YAML), e.g. eval/search/table1.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output_dir, "Folder for each trial's results and table.md")->required();
  cmd->add_option("--jobs", o->jobs, "Trials run at once")->check(CLI::Range(1, 256))->capture_default_str();
  return cmd;
}

int RunSearchTableCommand(const SearchTableCommandOptions& options) {
  auto spec = eval::LoadSearchTable(options.table_path);
  if (!spec) return Fail(spec.error().ToString());
  std::error_code ec;
  std::filesystem::create_directories(options.output_dir, ec);
  if (auto problem = frontend::PrepareOutputFolder(options.output_dir)) return Fail(problem->ToString());
  auto failed = eval::RunSearchTable(spec.value(), options.output_dir, options.jobs, [](int done, int total) {
    std::cerr << "\rcontextslam search-table: " << done << "/" << total << " trials" << std::flush;
    if (done == total) std::cerr << "\n";
  });
  if (!failed) return Fail(failed.error().ToString());
  auto table = eval::SearchTableMarkdown(spec.value(), options.output_dir);
  if (!table) return Fail(table.error().ToString());
  std::cout << table.value();
  auto written =
      frontend::WriteFileAtomically((std::filesystem::path(options.output_dir) / "table.md").string(), table.value());
  if (!written) return Fail(written.error().ToString());
  if (failed.value() > 0) return Fail(std::to_string(failed.value()) + " trials failed to run (see above)");
  return 0;
}

}  // namespace contextslam::apps
