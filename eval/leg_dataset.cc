#include "eval/leg_dataset.h"

#include <cassert>

#include "eval/simulator.h"

namespace contextslam::eval {

bool IsLegCluster(const frontend::legs::ScanCluster& cluster, const std::vector<int>& hit_person) {
  std::size_t on_legs = 0;
  for (std::size_t i = cluster.first_beam; i <= cluster.last_beam; ++i) on_legs += hit_person[i] >= 0 ? 1 : 0;
  return 2 * on_legs > cluster.size();
}

frontend::Result<std::vector<LabelledScan>> SimulateLabelledScans(const World& world, int route, std::uint64_t seed,
                                                                  std::size_t stride,
                                                                  const frontend::legs::ClusterOptions& clusters) {
  SimulatorOptions options;
  options.route = route;
  options.seed = seed;
  options.context = false;
  options.leg_labels = true;
  auto sim = Simulate(world, options);
  if (!sim) return sim.error();
  std::vector<LabelledScan> out;
  std::size_t k = 0;
  for (const frontend::CarmenMessage& message : sim.value().log.messages) {
    const auto* laser = std::get_if<frontend::CarmenLaser>(&message);
    if (laser == nullptr) continue;
    const std::size_t index = k++;
    if (stride > 1 && index % stride != 0) continue;
    std::vector<int> hit_person;
    for (const LegHit& hit : sim.value().leg_hits[index]) hit_person.push_back(hit.person);
    LabelledScan labelled;
    labelled.scan = laser->scan;
    labelled.clusters = frontend::legs::ClusterScan(labelled.scan, clusters);
    for (const auto& cluster : labelled.clusters) labelled.is_leg.push_back(IsLegCluster(cluster, hit_person));
    out.push_back(std::move(labelled));
  }
  return out;
}

double DetectionCounts::Precision() const {
  const std::size_t called = true_positives + false_positives;
  return called == 0 ? 1.0 : static_cast<double>(true_positives) / static_cast<double>(called);
}

double DetectionCounts::Recall() const {
  const std::size_t legs = true_positives + false_negatives;
  return legs == 0 ? 1.0 : static_cast<double>(true_positives) / static_cast<double>(legs);
}

DetectionCounts& DetectionCounts::operator+=(const DetectionCounts& o) {
  true_positives += o.true_positives;
  false_positives += o.false_positives;
  false_negatives += o.false_negatives;
  true_negatives += o.true_negatives;
  return *this;
}

DetectionCounts ScoreDetector(const frontend::legs::LegDetector& detector, const std::vector<LabelledScan>& scans) {
  DetectionCounts counts;
  for (const LabelledScan& s : scans) {
    const frontend::legs::LegDetections detections = detector.Detect(s.scan);
    assert(detections.candidates.size() == s.is_leg.size());
    for (std::size_t i = 0; i < s.is_leg.size() && i < detections.candidates.size(); ++i) {
      const bool called = detections.candidates[i].confidence >= detector.options().threshold;
      if (called && s.is_leg[i]) ++counts.true_positives;
      if (called && !s.is_leg[i]) ++counts.false_positives;
      if (!called && s.is_leg[i]) ++counts.false_negatives;
      if (!called && !s.is_leg[i]) ++counts.true_negatives;
    }
  }
  return counts;
}

}  // namespace contextslam::eval
