#include "frontend/legs/leg_classifier.h"

#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

namespace contextslam::frontend::legs {
namespace {

cv::Mat Row(const ClusterFeatures& features) {
  cv::Mat row(1, kFeatureCount, CV_32F);
  for (int i = 0; i < kFeatureCount; ++i) row.at<float>(0, i) = features[static_cast<std::size_t>(i)];
  return row;
}

}  // namespace

LegClassifier LegClassifier::Train(const std::vector<ClusterFeatures>& features, const std::vector<bool>& is_leg,
                                   const ForestOptions& options) {
  cv::Mat samples(static_cast<int>(features.size()), kFeatureCount, CV_32F);
  cv::Mat labels(static_cast<int>(features.size()), 1, CV_32S);
  for (std::size_t i = 0; i < features.size(); ++i) {
    Row(features[i]).copyTo(samples.row(static_cast<int>(i)));
    labels.at<int>(static_cast<int>(i), 0) = is_leg[i] ? 1 : 0;
  }
  cv::Ptr<cv::ml::RTrees> forest = cv::ml::RTrees::create();
  forest->setMaxDepth(options.max_depth);
  forest->setMinSampleCount(options.min_sample_count);
  forest->setActiveVarCount(options.active_var_count);
  forest->setCalculateVarImportance(false);
  forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.trees, 0.0));
  // The forest draws its bootstrap samples and split features from OpenCV's global generator.
  cv::theRNG().state = options.seed;
  forest->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, labels));
  return LegClassifier(forest);  // cv::Ptr is a std::shared_ptr
}

Result<LegClassifier> LegClassifier::Load(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    return InputError{path, 0, "leg model not found (train one with `contextslam train-legs`)"};
  }
  cv::Ptr<cv::ml::RTrees> forest;
  try {
    cv::FileStorage storage(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML);
    if (!storage.isOpened()) return InputError{path, 0, "cannot read the leg model (not OpenCV YAML)"};
    const cv::FileNode root = storage.getFirstTopLevelNode();
    if (root.empty() || !root.isMap()) return InputError{path, 0, "not a leg model: no forest in the file"};
    forest = cv::ml::RTrees::create();
    forest->read(root);
  } catch (const cv::Exception& e) {
    return InputError{path, 0, "not a valid leg model: " + e.msg};
  }
  if (!forest->isTrained() || !forest->isClassifier()) {
    return InputError{path, 0, "not a valid leg model: the file holds no trained random forest classifier"};
  }
  if (forest->getVarCount() != kFeatureCount) {
    return InputError{path, 0,
                      "leg model made for " + std::to_string(forest->getVarCount()) + " features, this build has " +
                          std::to_string(kFeatureCount) + " (retrain it with `contextslam train-legs`)"};
  }
  return LegClassifier(forest);  // cv::Ptr is a std::shared_ptr
}

std::optional<InputError> LegClassifier::Save(const std::string& path) const {
  try {
    cv::FileStorage storage(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!storage.isOpened()) return InputError{path, 0, "cannot write the leg model"};
    // The layout of cv::Algorithm::save, so OpenCV's own RTrees::load reads it too.
    storage << forest_->getDefaultName() << "{";
    forest_->write(storage);
    storage << "}";
  } catch (const cv::Exception& e) {
    return InputError{path, 0, "cannot write the leg model: " + e.msg};
  }
  return std::nullopt;
}

double LegClassifier::Probability(const ClusterFeatures& features) const {
  cv::Mat votes;
  forest_->getVotes(Row(features), votes, 0);
  // Row 0 holds the class labels, row 1 each class's votes.
  double leg = 0.0, total = 0.0;
  for (int c = 0; c < votes.cols; ++c) {
    const double v = votes.at<int>(1, c);
    total += v;
    if (votes.at<int>(0, c) == 1) leg += v;
  }
  return total > 0.0 ? leg / total : 0.0;
}

int LegClassifier::trees() const { return static_cast<int>(forest_->getRoots().size()); }

}  // namespace contextslam::frontend::legs
