#include "apps/train_legs_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "eval/leg_dataset.h"
#include "eval/world_loader.h"
#include "frontend/legs/leg_classifier.h"
#include "frontend/legs/leg_detector.h"

namespace contextslam::apps {
namespace {

namespace legs = frontend::legs;

int Fail(const std::string& reason) {
  std::cerr << "contextslam train-legs: " << reason << "\n";
  return 1;
}

// Every route of every world in 'paths' with every seed of 'seeds', labelled.
frontend::Result<std::vector<eval::LabelledScan>> Collect(const std::vector<std::string>& paths,
                                                          const std::vector<std::uint64_t>& seeds, std::size_t stride) {
  std::vector<eval::LabelledScan> all;
  for (const std::string& path : paths) {
    auto world = eval::LoadWorld(path);
    if (!world) return world.error();
    for (int route = 0; route < static_cast<int>(world.value().routes.size()); ++route) {
      for (const std::uint64_t seed : seeds) {
        auto scans = eval::SimulateLabelledScans(world.value(), route, seed, stride, legs::ClusterOptions());
        if (!scans) return scans.error();
        for (auto& s : scans.value()) all.push_back(std::move(s));
      }
    }
  }
  return all;
}

void PrintRow(const std::string& name, const std::vector<eval::LabelledScan>& scans,
              const legs::LegDetector& detector) {
  const eval::DetectionCounts c = eval::ScoreDetector(detector, scans);
  const std::size_t clusters = c.true_positives + c.false_positives + c.false_negatives + c.true_negatives;
  std::printf("%-40s %7zu %9zu %7zu %6zu %6zu %9.3f %6.3f\n", name.c_str(), scans.size(), clusters,
              c.true_positives + c.false_negatives, c.false_positives, c.false_negatives, c.Precision(), c.Recall());
}

std::string Seeds(const std::vector<std::uint64_t>& seeds) {
  std::string text;
  for (const auto s : seeds) text += (text.empty() ? "" : ",") + std::to_string(s);
  return text;
}

}  // namespace

CLI::App* AddTrainLegsCommand(CLI::App& app, TrainLegsCommandOptions* o) {
  CLI::App* cmd =
      app.add_subcommand("train-legs", "Train the leg detector's random forest on scans simulated in the given worlds");
  cmd->add_option("WORLD", o->worlds, "World files to train on (every route, with --seeds)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output_model, "Model to write (OpenCV YAML)")->required();
  cmd->add_option("--test-world", o->test_worlds, "World files only scored, with --test-seeds (repeatable)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--seeds", o->seeds, "Simulation seeds to train on")->delimiter(',')->capture_default_str();
  cmd->add_option("--test-seeds", o->test_seeds, "Held-out simulation seeds to score on")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--scan-stride", o->scan_stride, "Use every n-th scan of a run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--trees", o->trees, "Trees in the forest")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--forest-seed", o->forest_seed, "Seed of the forest's training")->capture_default_str();
  cmd->add_option("--threshold", o->threshold, "Leg confidence the table is scored at")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  return cmd;
}

int RunTrainLegsCommand(const TrainLegsCommandOptions& options) {
  for (const std::uint64_t seed : options.test_seeds) {
    for (const std::uint64_t train : options.seeds) {
      if (seed == train) return Fail("seed " + std::to_string(seed) + " is both a training and a test seed");
    }
  }
  for (const std::string& test : options.test_worlds) {
    for (const std::string& world : options.worlds) {
      std::error_code error;
      if (std::filesystem::equivalent(test, world, error)) {
        return Fail(test + " is both a training and a test world");
      }
    }
  }
  auto train = Collect(options.worlds, options.seeds, options.scan_stride);
  if (!train) return Fail(train.error().ToString());
  std::vector<legs::ClusterFeatures> features;
  std::vector<bool> labels;
  for (const eval::LabelledScan& s : train.value()) {
    for (std::size_t i = 0; i < s.clusters.size(); ++i) {
      features.push_back(legs::ComputeFeatures(s.scan, s.clusters[i]));
      labels.push_back(s.is_leg[i]);
    }
  }
  std::size_t leg_count = 0;
  for (const bool l : labels) leg_count += l ? 1 : 0;
  if (leg_count == 0 || leg_count == labels.size()) {
    return Fail("the training scans need both leg and other clusters (" + std::to_string(leg_count) + " legs of " +
                std::to_string(labels.size()) + " clusters)");
  }
  std::cout << "contextslam train-legs: " << train.value().size() << " scans, " << labels.size() << " clusters ("
            << leg_count << " legs) from seeds " << Seeds(options.seeds) << "\n";
  legs::ForestOptions forest;
  forest.trees = options.trees;
  forest.seed = options.forest_seed;
  const legs::LegClassifier classifier = legs::LegClassifier::Train(features, labels, forest);
  if (auto error = classifier.Save(options.output_model)) return Fail(error->ToString());

  legs::LegDetectorOptions detector_options;
  detector_options.threshold = options.threshold;
  const legs::LegDetector detector(classifier, detector_options);
  char header[64];
  std::snprintf(header, sizeof header, "split (threshold %.2f)", options.threshold);
  std::printf("%-40s %7s %9s %7s %6s %6s %9s %6s\n", header, "scans", "clusters", "legs", "FP", "FN", "precision",
              "recall");
  PrintRow("train (seeds " + Seeds(options.seeds) + ")", train.value(), detector);
  auto held_seeds = Collect(options.worlds, options.test_seeds, options.scan_stride);
  if (!held_seeds) return Fail(held_seeds.error().ToString());
  PrintRow("held-out seeds " + Seeds(options.test_seeds), held_seeds.value(), detector);
  for (const std::string& path : options.test_worlds) {
    auto held_world = Collect({path}, options.test_seeds, options.scan_stride);
    if (!held_world) return Fail(held_world.error().ToString());
    PrintRow("held-out world " + std::filesystem::path(path).stem().string(), held_world.value(), detector);
  }
  std::cout << "contextslam train-legs: " << classifier.trees() << " trees -> " << options.output_model << "\n";
  return 0;
}

}  // namespace contextslam::apps
