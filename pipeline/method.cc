#include "pipeline/method.h"

namespace contextslam::pipeline {

const char* MethodName(Method method) {
  switch (method) {
    case Method::kOdometry:
      return "odometry";
    case Method::kRbpf:
      return "rbpf";
    case Method::kContextSlam:
      return "contextslam";
    case Method::kFused:
      return "fused";
  }
  return "?";
}

std::optional<Method> ParseMethod(const std::string& name) {
  for (Method m : {Method::kOdometry, Method::kRbpf, Method::kContextSlam, Method::kFused}) {
    if (name == MethodName(m)) return m;
  }
  return std::nullopt;
}

std::vector<std::string> MethodNames() {
  std::vector<std::string> names;
  for (Method m : {Method::kOdometry, Method::kRbpf, Method::kContextSlam, Method::kFused})
    names.push_back(MethodName(m));
  return names;
}

}  // namespace contextslam::pipeline
