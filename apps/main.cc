// contextslam: context maps of stores from laser, odometry and text (see README.md).
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/bench_command.h"
#include "apps/bench_vision_command.h"
#include "apps/convert_command.h"
#include "apps/eval_command.h"
#include "apps/info_command.h"
#include "apps/legs_command.h"
#include "apps/map_command.h"
#include "apps/ocr_command.h"
#include "apps/optimize_command.h"
#include "apps/search_command.h"
#include "apps/search_table_command.h"
#include "apps/simulate_command.h"
#include "apps/study_command.h"
#include "apps/tags_command.h"
#include "apps/train_legs_command.h"
#include "frontend/file_io.h"

int main(int argc, char** argv) {
  contextslam::frontend::RemoveTemporariesOnSignal();
  CLI::App app{"contextslam: occupancy maps annotated with text landmarks, from CARMEN logs and ROS bags"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "contextslam 0.1.0");

  contextslam::apps::MapCommandOptions map_options;
  CLI::App* map = contextslam::apps::AddMapCommand(app, &map_options);
  contextslam::apps::SimulateCommandOptions simulate_options;
  CLI::App* simulate = contextslam::apps::AddSimulateCommand(app, &simulate_options);
  contextslam::apps::EvalCommandOptions eval_options;
  CLI::App* eval = contextslam::apps::AddEvalCommand(app, &eval_options);
  contextslam::apps::BenchCommandOptions bench_options;
  CLI::App* bench = contextslam::apps::AddBenchCommand(app, &bench_options);
  contextslam::apps::OptimizeCommandOptions optimize_options;
  CLI::App* optimize = contextslam::apps::AddOptimizeCommand(app, &optimize_options);
  contextslam::apps::SearchCommandOptions search_options;
  CLI::App* search = contextslam::apps::AddSearchCommand(app, &search_options);
  contextslam::apps::SearchTableCommandOptions search_table_options;
  CLI::App* search_table = contextslam::apps::AddSearchTableCommand(app, &search_table_options);
  contextslam::apps::StudyCommandOptions study_options;
  CLI::App* study = contextslam::apps::AddStudyCommand(app, &study_options);
  contextslam::apps::ConvertCommandOptions convert_options;
  CLI::App* convert = contextslam::apps::AddConvertCommand(app, &convert_options);
  contextslam::apps::InfoCommandOptions info_options;
  CLI::App* info = contextslam::apps::AddInfoCommand(app, &info_options);
  contextslam::apps::TrainLegsCommandOptions train_legs_options;
  CLI::App* train_legs = contextslam::apps::AddTrainLegsCommand(app, &train_legs_options);
  contextslam::apps::LegsCommandOptions legs_options;
  CLI::App* legs = contextslam::apps::AddLegsCommand(app, &legs_options);
  contextslam::apps::OcrCommandOptions ocr_options;
  CLI::App* ocr = contextslam::apps::AddOcrCommand(app, &ocr_options);
  contextslam::apps::TagsCommandOptions tags_options;
  CLI::App* tags = contextslam::apps::AddTagsCommand(app, &tags_options);
  contextslam::apps::BenchVisionCommandOptions bench_vision_options;
  CLI::App* bench_vision = contextslam::apps::AddBenchVisionCommand(app, &bench_vision_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (map->parsed()) return contextslam::apps::RunMapCommand(map_options);
  if (simulate->parsed()) return contextslam::apps::RunSimulateCommand(simulate_options);
  if (eval->parsed()) return contextslam::apps::RunEvalCommand(eval_options);
  if (bench->parsed()) return contextslam::apps::RunBenchCommand(bench_options);
  if (optimize->parsed()) return contextslam::apps::RunOptimizeCommand(optimize_options);
  if (search->parsed()) return contextslam::apps::RunSearchCommand(search_options);
  if (search_table->parsed()) return contextslam::apps::RunSearchTableCommand(search_table_options);
  if (convert->parsed()) return contextslam::apps::RunConvertCommand(convert_options);
  if (info->parsed()) return contextslam::apps::RunInfoCommand(info_options);
  if (train_legs->parsed()) return contextslam::apps::RunTrainLegsCommand(train_legs_options);
  if (legs->parsed()) return contextslam::apps::RunLegsCommand(legs_options);
  if (ocr->parsed()) return contextslam::apps::RunOcrCommand(ocr_options);
  if (tags->parsed()) return contextslam::apps::RunTagsCommand(tags_options);
  if (bench_vision->parsed()) return contextslam::apps::RunBenchVisionCommand(bench_vision_options);
  if (study->parsed()) {
    return contextslam::apps::RunStudyCommand(study_options, study->get_subcommand("merge")->parsed());
  }
  return 1;
}
