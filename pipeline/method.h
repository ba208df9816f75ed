#pragma once

#include <optional>
#include <string>
#include <vector>

namespace contextslam::pipeline {

// How a session turns frames into a map.
enum class Method {
  kOdometry,     // dead reckoning: every scan at its odometry pose, the floor every method must beat
  kRbpf,         // the particle filter without context: the GMapping-class baseline
  kContextSlam,  // the particle filter with text landmarks (the paper's Algorithm 1)
  kFused,        // contextSLAM cross-checked and re-solved by the pose-graph backend
};

// The method's command-line name ("odometry", "rbpf", "contextslam", "fused").
const char* MethodName(Method method);

// The method of a command-line name, or nothing for an unknown name.
std::optional<Method> ParseMethod(const std::string& name);

// Every command-line name, in the order of the enum.
std::vector<std::string> MethodNames();

// Whether the method runs the particle filter, and whether it reads text landmarks.
inline bool RunsFilter(Method method) { return method != Method::kOdometry; }
inline bool UsesContext(Method method) { return method == Method::kContextSlam || method == Method::kFused; }

}  // namespace contextslam::pipeline
