#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "frontend/laser_scan.h"
#include "frontend/legs/cluster_features.h"
#include "frontend/legs/leg_classifier.h"
#include "frontend/legs/scan_clusters.h"

namespace contextslam::frontend::legs {

struct LegDetectorOptions {
  ClusterOptions clusters;
  // Clusters at or above this confidence are legs.
  double threshold = 0.5;
  // Two clusters whose centres lie this far apart can be a person's two legs; each then raises
  // the other's confidence: c' = 1 - (1 - c)·(1 - pair_gain·c_other).
  double pair_min_distance_m = 0.1;
  double pair_max_distance_m = 0.5;
  double pair_gain = 0.5;
  // A leg farther than a few metres spans only one or two beams, too few to classify. Such a
  // fragment standing at least fragment_min_jump_m in front of what lies on both sides of it is
  // dropped from the map like a leg (walls are long; what is that small and alone is most
  // likely a leg, and it would otherwise be painted where a person once stood).
  bool drop_fragments = true;
  double fragment_min_jump_m = 0.3;
  double fragment_max_width_m = 0.2;
};

// One classified cluster.
struct LegCandidate {
  ScanCluster cluster;
  ClusterFeatures features{};
  double probability = 0.0;                            // the forest's
  double confidence = 0.0;                             // after pair boosting
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();  // laser frame: the leg's axis, estimated
};

// A person: the midpoint of a pair of legs, or a single leg.
struct PersonDetection {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();  // laser frame
  double confidence = 0.0;
  std::vector<std::size_t> legs;  // indices into the candidates
};

struct LegDetections {
  std::vector<LegCandidate> candidates;  // every cluster, in beam order
  std::vector<PersonDetection> people;   // from the candidates at or above the threshold
  std::vector<ScanCluster> fragments;    // isolated runs too short to classify (drop_fragments)
};

// Finds legs in a scan (Section 3.3): clusters (ClusterScan), their features, the forest's
// probability, pair boosting, people.
class LegDetector {
 public:
  LegDetector(LegClassifier classifier, const LegDetectorOptions& options = LegDetectorOptions())
      : classifier_(std::move(classifier)), options_(options) {}

  LegDetections Detect(const LaserScan& scan) const;

  const LegDetectorOptions& options() const { return options_; }
  const LegClassifier& classifier() const { return classifier_; }

 private:
  LegClassifier classifier_;
  LegDetectorOptions options_;
};

// Raises the confidence of candidates that have a likely partner leg pair_min..max_distance_m
// away (LegDetectorOptions), from their probabilities.
void BoostPairs(const LegDetectorOptions& options, std::vector<LegCandidate>* candidates);

// Per-beam static weights of 'scan' (LaserScan::static_weights) from 'detections': 1 outside
// leg clusters; in a cluster of confidence c at or above the threshold,
// drop_below · (1 - c·(1 - d/2)), d the beam's distance from the cluster's centre beam over its
// half-width: always below 'drop_below' (the weight below which mapping skips a beam), lower
// the more certain the leg, lowest at the centre. Fragments get drop_below / 2.
std::vector<float> StaticWeights(const LaserScan& scan, const LegDetections& detections, double threshold,
                                 double drop_below);

}  // namespace contextslam::frontend::legs
