#include "apps/convert_command.h"

#include <iostream>

#include "apps/map_command.h"
#include "frontend/carmen_log_writer.h"
#include "frontend/log_format.h"
#include "frontend/ros_bag_writer.h"

namespace contextslam::apps {
namespace {

int Fail(const std::string& reason) {
  std::cerr << "contextslam convert: " << reason << "\n";
  return 1;
}

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

CLI::App* AddConvertCommand(CLI::App& app, ConvertCommandOptions* o) {
  CLI::App* convert = app.add_subcommand("convert", "Convert a CARMEN log to a ROS 1 bag or back");
  convert->add_option("IN", o->input, "CARMEN log or ROS 1 bag (told apart by content)")
      ->required()
      ->check(CLI::ExistingFile);
  convert->add_option("-o,--output", o->output, "Output: .bag for a ROS 1 bag, else a CARMEN log (.gz compresses)")
      ->required();
  AddBagTopicOptions(*convert, &o->bag);
  return convert;
}

int RunConvertCommand(const ConvertCommandOptions& options) {
  const auto format = frontend::DetectLogFormat(options.input);
  if (!format) return Fail(format.error().ToString());
  frontend::CarmenReadOptions read_options;
  // A CARMEN log keeps its line order (a bag numbers each topic's messages in it); a bag, whose
  // topics share no order at equal times, is read in time order.
  read_options.file_order = format.value() == frontend::LogFormat::kCarmen;
  auto log = frontend::ReadLog(options.input, read_options, options.bag);
  if (!log) return Fail(log.error().ToString());
  const bool to_bag = EndsWith(options.output, ".bag");
  const auto written = to_bag ? frontend::WriteRosBag(options.output, log.value())
                              : frontend::WriteCarmenLog(options.output, log.value());
  if (!written) return Fail(written.error().ToString());
  std::string counts;
  for (const auto& [name, count] : log.value().report.message_counts) {
    counts += (counts.empty() ? "" : ", ") + std::to_string(count) + " " + name;
  }
  std::cerr << "contextslam convert: " << options.input << " -> " << options.output << " ("
            << (to_bag ? "ROS 1 bag" : "CARMEN log") << "): " << counts << "\n";
  return 0;
}

}  // namespace contextslam::apps
