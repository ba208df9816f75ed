#include "apps/info_command.h"

#include <iostream>

#include "frontend/log_summary.h"

namespace contextslam::apps {

CLI::App* AddInfoCommand(CLI::App& app, InfoCommandOptions* o) {
  CLI::App* info = app.add_subcommand("info", "Summarize a CARMEN log or a ROS 1 bag: streams, rates, lasers");
  info->add_option("IN", o->input, "CARMEN log or ROS 1 bag")->required()->check(CLI::ExistingFile);
  return info;
}

int RunInfoCommand(const InfoCommandOptions& options) {
  const auto summary = frontend::SummarizeLog(options.input);
  if (!summary) {
    std::cerr << "contextslam info: " << summary.error().ToString() << "\n";
    return 1;
  }
  std::cout << frontend::FormatLogSummary(summary.value());
  return 0;
}

}  // namespace contextslam::apps
