#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "frontend/ros_bag_reader.h"
#include "frontend/ros_bag_support.h"

namespace contextslam::frontend::ros_bag {

// Topics by message type, and every topic's types (a topic may have several connections).
struct BagTopics {
  std::map<std::string, std::set<std::string>> types_by_topic;

  std::vector<std::string> OfType(const std::string& type) const {
    std::vector<std::string> topics;
    for (const auto& [topic, types] : types_by_topic) {
      if (types.count(type) != 0) topics.push_back(topic);
    }
    return topics;
  }
  bool Has(const std::string& topic) const { return types_by_topic.count(topic) != 0; }
  std::string TypesOf(const std::string& topic) const {
    return Join(std::vector<std::string>(types_by_topic.at(topic).begin(), types_by_topic.at(topic).end()));
  }
};

// The topics this read uses; 'odom' empty means odometry from /tf.
struct ChosenTopics {
  std::string scan, odom, context, truth;
};

// The topics to read from a bag of 'bag''s topics, as 'options' asks (ReadRosBag's rules);
// throws BagError when a topic is missing, ambiguous or of the wrong type.
ChosenTopics ChooseTopics(const BagTopics& bag, const BagTopicOptions& options);

}  // namespace contextslam::frontend::ros_bag
