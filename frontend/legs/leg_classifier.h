#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frontend/input_error.h"
#include "frontend/legs/cluster_features.h"

namespace cv::ml {
class RTrees;
}

namespace contextslam::frontend::legs {

struct ForestOptions {
  // Sized so the shipped model stays near 1 MB; deeper or more trees gained nothing held out
  // (docs/legs.md).
  int trees = 40;
  int max_depth = 10;
  int min_sample_count = 10;
  // Features tried at each split; 0: the square root of their number (OpenCV's default).
  int active_var_count = 0;
  std::uint64_t seed = 1;  // training is deterministic for a seed
};

// A random forest (cv::ml::RTrees) that tells leg clusters from the rest by their features.
class LegClassifier {
 public:
  // Trains on 'features' with 'is_leg' labels (the same length).
  static LegClassifier Train(const std::vector<ClusterFeatures>& features, const std::vector<bool>& is_leg,
                             const ForestOptions& options = ForestOptions());
  // Reads a model written by Save. Errors name the file: missing, not OpenCV YAML, not a trained
  // forest, or made for another set of features.
  static Result<LegClassifier> Load(const std::string& path);
  // Writes the model in OpenCV's YAML format.
  std::optional<InputError> Save(const std::string& path) const;

  // Fraction of the trees that vote "leg", in [0, 1].
  double Probability(const ClusterFeatures& features) const;

  int trees() const;

 private:
  explicit LegClassifier(std::shared_ptr<cv::ml::RTrees> forest) : forest_(std::move(forest)) {}
  std::shared_ptr<cv::ml::RTrees> forest_;  // shared: prediction is const and thread-safe
};

}  // namespace contextslam::frontend::legs
