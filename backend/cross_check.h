#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "frontend/pose2.h"

namespace contextslam::backend {

struct CrossCheckOptions {
  // A keyframe where the filter and the graph differ by more than this is listed.
  double max_translation_m = 0.25;
  double max_rotation_rad = 0.05;
};

// How far the filter's keyframe poses are from the graph's (both in the same frame: the graph's
// gauge is the filter's first keyframe).
enum class CrossCheckVerdict { kAgree, kDisagree };

// "agree" or "disagree", as report.json names them.
const char* CrossCheckVerdictName(CrossCheckVerdict verdict);

struct CrossCheck {
  double mean_translation_m = 0.0;
  double max_translation_m = 0.0;
  double mean_rotation_rad = 0.0;
  double max_rotation_rad = 0.0;
  std::vector<std::size_t> disagreeing_keyframes;  // positions in the keyframe list
  // kAgree when no keyframe exceeds the thresholds.
  CrossCheckVerdict verdict = CrossCheckVerdict::kAgree;
};

CrossCheck CompareTrajectories(const std::vector<frontend::Pose2>& filter, const std::vector<frontend::Pose2>& graph,
                               const CrossCheckOptions& options);

}  // namespace contextslam::backend
