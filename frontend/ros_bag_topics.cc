#include "frontend/ros_bag_topics.h"

#include <algorithm>

#include "frontend/ros_bag_support.h"

namespace contextslam::frontend::ros_bag {
namespace {

// Checks that 'topic' is in the bag and holds 'type' only.
void RequireTopic(const BagTopics& bag, const std::string& topic, const std::string& type, const std::string& flag) {
  if (!bag.Has(topic)) {
    const auto candidates = bag.OfType(type);
    throw BagError{"no topic " + topic + " (" + flag + "); " + type +
                   " topics: " + (candidates.empty() ? "none" : Join(candidates))};
  }
  const auto& types = bag.types_by_topic.at(topic);
  if (types.size() != 1 || *types.begin() != type) {
    throw BagError{"topic " + topic + " holds " + bag.TypesOf(topic) + ", not " + type};
  }
}

}  // namespace

ChosenTopics ChooseTopics(const BagTopics& bag, const BagTopicOptions& options) {
  ChosenTopics chosen;
  if (!options.scan_topic.empty()) {
    RequireTopic(bag, options.scan_topic, kLaserScanType, "--scan-topic");
    chosen.scan = options.scan_topic;
  } else {
    const auto scans = bag.OfType(kLaserScanType);
    if (scans.empty()) throw BagError{std::string("holds no ") + kLaserScanType + " topic"};
    if (scans.size() > 1) {
      throw BagError{"holds several " + std::string(kLaserScanType) + " topics (" + Join(scans) +
                     "): choose one with --scan-topic"};
    }
    chosen.scan = scans.front();
    RequireTopic(bag, chosen.scan, kLaserScanType, "--scan-topic");
  }
  if (bag.Has(options.truth_topic)) {
    RequireTopic(bag, options.truth_topic, kOdometryType, "--truth-topic");
    chosen.truth = options.truth_topic;
  }
  if (!options.odom_topic.empty()) {
    RequireTopic(bag, options.odom_topic, kOdometryType, "--odom-topic");
    chosen.odom = options.odom_topic;
  } else {
    auto odometry = bag.OfType(kOdometryType);
    odometry.erase(std::remove(odometry.begin(), odometry.end(), chosen.truth), odometry.end());
    if (odometry.size() > 1) {
      throw BagError{"holds several " + std::string(kOdometryType) + " topics (" + Join(odometry) +
                     "): choose one with --odom-topic"};
    }
    if (!odometry.empty()) {
      chosen.odom = odometry.front();
      RequireTopic(bag, chosen.odom, kOdometryType, "--odom-topic");
    }
  }
  if (!options.context_topic.empty()) {
    RequireTopic(bag, options.context_topic, kStringType, "--context-topic");
    chosen.context = options.context_topic;
  } else if (bag.Has(kDefaultContextTopic)) {
    RequireTopic(bag, kDefaultContextTopic, kStringType, "--context-topic");
    chosen.context = kDefaultContextTopic;
  }
  for (const char* tf_topic : {kTfTopic, kTfStaticTopic}) {
    if (bag.Has(tf_topic)) RequireTopic(bag, tf_topic, kTfType, "transforms");
  }
  if (chosen.odom.empty() && !bag.Has(kTfTopic)) {
    throw BagError{"no odometry: no " + std::string(kOdometryType) + " topic and no " + kTfTopic + " (" +
                   options.odom_frame + " -> " + options.base_frame + ")"};
  }
  return chosen;
}

}  // namespace contextslam::frontend::ros_bag
