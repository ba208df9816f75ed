#include "frontend/perception/context_log_merge.h"

#include <algorithm>
#include <variant>

namespace contextslam::frontend::perception {
namespace {

std::string Host(const CarmenMessage& message) {
  return std::visit([](const auto& m) { return m.stamp.host; }, message);
}

}  // namespace

void MergeContextFrames(CarmenLog& log, std::vector<CarmenContext> frames) {
  std::stable_sort(frames.begin(), frames.end(), [](const CarmenContext& a, const CarmenContext& b) {
    return a.stamp.timestamp_s < b.stamp.timestamp_s;
  });
  const std::string host = log.messages.empty() ? std::string("nohost") : Host(log.messages.front());
  std::vector<CarmenMessage> merged;
  merged.reserve(log.messages.size() + frames.size());
  std::size_t next = 0;
  for (CarmenMessage& message : log.messages) {
    while (next < frames.size() && frames[next].stamp.timestamp_s < MessageTime(message)) {
      merged.emplace_back(std::move(frames[next++]));
    }
    merged.push_back(std::move(message));
  }
  while (next < frames.size()) merged.emplace_back(std::move(frames[next++]));
  for (CarmenMessage& message : merged) {
    if (auto* context = std::get_if<CarmenContext>(&message); context != nullptr && context->stamp.host.empty()) {
      context->stamp.host = host;
    }
  }
  log.messages = std::move(merged);
}

}  // namespace contextslam::frontend::perception
