#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "eval/world.h"
#include "frontend/input_error.h"
#include "frontend/laser_scan.h"
#include "frontend/legs/leg_detector.h"
#include "frontend/legs/scan_clusters.h"

namespace contextslam::eval {

// One simulated scan with its clusters and which of them are legs: the training and test data of
// the leg detector.
struct LabelledScan {
  frontend::LaserScan scan;
  std::vector<frontend::legs::ScanCluster> clusters;  // ClusterScan(scan, options)
  std::vector<bool> is_leg;                           // per cluster
};

// Whether most beams of 'cluster' ended on a leg ('hit_person' per beam, -1 for none).
bool IsLegCluster(const frontend::legs::ScanCluster& cluster, const std::vector<int>& hit_person);

// Drives route 'route' of 'world' with 'seed' (eval/simulator.h) and keeps every 'stride'-th
// scan, clustered with 'clusters' and labelled from the simulator's per-beam ground truth.
frontend::Result<std::vector<LabelledScan>> SimulateLabelledScans(const World& world, int route, std::uint64_t seed,
                                                                  std::size_t stride,
                                                                  const frontend::legs::ClusterOptions& clusters);

// Per-cluster counts of a detector against the labels.
struct DetectionCounts {
  std::size_t true_positives = 0;
  std::size_t false_positives = 0;
  std::size_t false_negatives = 0;
  std::size_t true_negatives = 0;

  double Precision() const;  // 1 when nothing was called a leg
  double Recall() const;     // 1 when there was no leg
  DetectionCounts& operator+=(const DetectionCounts& other);
};

// Runs 'detector' on every scan and counts its calls (confidence at or above its threshold)
// against the labels. The detector must cluster as the scans were clustered.
DetectionCounts ScoreDetector(const frontend::legs::LegDetector& detector, const std::vector<LabelledScan>& scans);

}  // namespace contextslam::eval
