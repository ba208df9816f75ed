#include "frontend/legs/leg_detector.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace contextslam::frontend::legs {
namespace {

// A leg's axis lies behind the points on its front: the fitted circle's centre when the fit
// looks like a leg, else the centroid pushed back by a typical leg radius.
Eigen::Vector2d LegCenter(const ScanCluster& cluster) {
  const Eigen::Vector2d centroid = cluster.Centroid();
  const CircleFit circle = FitCircle(cluster.points_m);
  if (circle.radius_m < 0.25 && circle.center_m.norm() > centroid.norm()) return circle.center_m;
  constexpr double kTypicalLegRadiusM = 0.06;
  return centroid.norm() > 0.0 ? Eigen::Vector2d(centroid + kTypicalLegRadiusM * centroid.normalized()) : centroid;
}

}  // namespace

void BoostPairs(const LegDetectorOptions& options, std::vector<LegCandidate>* candidates) {
  for (LegCandidate& a : *candidates) {
    double best = 0.0;
    for (const LegCandidate& b : *candidates) {
      if (&a == &b) continue;
      const double d = (a.center_m - b.center_m).norm();
      if (d >= options.pair_min_distance_m && d <= options.pair_max_distance_m) best = std::max(best, b.probability);
    }
    a.confidence = 1.0 - (1.0 - a.probability) * (1.0 - options.pair_gain * best);
  }
}

LegDetections LegDetector::Detect(const LaserScan& scan) const {
  LegDetections out;
  ClusterOptions all = options_.clusters;
  all.min_beams = 1;
  for (ScanCluster& cluster : ClusterScan(scan, all)) {
    if (cluster.size() < options_.clusters.min_beams) {
      if (!options_.drop_fragments) continue;
      const ClusterFeatures f = ComputeFeatures(scan, cluster);
      if (f[kJumpBefore] >= options_.fragment_min_jump_m && f[kJumpAfter] >= options_.fragment_min_jump_m &&
          f[kWidth] <= options_.fragment_max_width_m) {
        out.fragments.push_back(std::move(cluster));
      }
      continue;
    }
    LegCandidate c;
    c.features = ComputeFeatures(scan, cluster);
    c.probability = classifier_.Probability(c.features);
    c.center_m = LegCenter(cluster);
    c.cluster = std::move(cluster);
    out.candidates.push_back(std::move(c));
  }
  BoostPairs(options_, &out.candidates);

  // People: the most confident legs first, each taking the nearest free leg in pairing range.
  std::vector<std::size_t> legs;
  for (std::size_t i = 0; i < out.candidates.size(); ++i) {
    if (out.candidates[i].confidence >= options_.threshold) legs.push_back(i);
  }
  std::stable_sort(legs.begin(), legs.end(), [&](std::size_t a, std::size_t b) {
    return out.candidates[a].confidence > out.candidates[b].confidence;
  });
  std::vector<bool> taken(out.candidates.size(), false);
  for (const std::size_t i : legs) {
    if (taken[i]) continue;
    taken[i] = true;
    std::optional<std::size_t> partner;
    double nearest = options_.pair_max_distance_m;
    for (const std::size_t j : legs) {
      if (taken[j]) continue;
      const double d = (out.candidates[i].center_m - out.candidates[j].center_m).norm();
      if (d <= nearest) {
        nearest = d;
        partner = j;
      }
    }
    PersonDetection person;
    person.legs = {i};
    person.center_m = out.candidates[i].center_m;
    person.confidence = out.candidates[i].confidence;
    if (partner) {
      taken[*partner] = true;
      person.legs.push_back(*partner);
      person.center_m = 0.5 * (person.center_m + out.candidates[*partner].center_m);
      person.confidence = std::max(person.confidence, out.candidates[*partner].confidence);
    }
    out.people.push_back(std::move(person));
  }
  return out;
}

std::vector<float> StaticWeights(const LaserScan& scan, const LegDetections& detections, double threshold,
                                 double drop_below) {
  std::vector<float> weights(scan.size(), 1.0f);
  for (const ScanCluster& f : detections.fragments) {
    for (std::size_t i = f.first_beam; i <= f.last_beam; ++i) weights[i] = static_cast<float>(0.5 * drop_below);
  }
  for (const LegCandidate& c : detections.candidates) {
    if (c.confidence < threshold) continue;
    const double centre = 0.5 * static_cast<double>(c.cluster.first_beam + c.cluster.last_beam);
    const double half = std::max(0.5, 0.5 * static_cast<double>(c.cluster.last_beam - c.cluster.first_beam));
    for (std::size_t i = c.cluster.first_beam; i <= c.cluster.last_beam; ++i) {
      const double d = std::min(1.0, std::abs(static_cast<double>(i) - centre) / half);
      weights[i] = static_cast<float>(drop_below * (1.0 - c.confidence * (1.0 - 0.5 * d)));
    }
  }
  return weights;
}

}  // namespace contextslam::frontend::legs
