#include <exception>
#include <set>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>

#include "frontend/fault_guard.h"
#include "frontend/log_summary.h"
#include "frontend/ros_conversions.h"

namespace contextslam::frontend {

namespace {

LogSummary Summarize(const std::string& path) {
  rosbag::Bag bag;
  bag.open(path, rosbag::bagmode::Read);
  LogSummary summary;
  summary.format = "ROS 1 bag";
  rosbag::View everything(bag);
  std::map<std::string, std::set<std::string>> types;
  for (const rosbag::ConnectionInfo* c : everything.getConnections()) types[c->topic].insert(c->datatype);
  if (everything.size() > 0) {
    summary.start_s = SecondsFromStamp(everything.getBeginTime().sec, everything.getBeginTime().nsec);
    summary.end_s = SecondsFromStamp(everything.getEndTime().sec, everything.getEndTime().nsec);
  }
  for (const auto& [topic, topic_types] : types) {
    rosbag::View view(bag, rosbag::TopicQuery(topic));
    LogSummary::Stream stream;
    stream.name = topic;
    for (const std::string& type : topic_types) stream.type += (stream.type.empty() ? "" : ", ") + type;
    stream.count = view.size();
    if (stream.count > 0) {
      stream.first_s = SecondsFromStamp(view.getBeginTime().sec, view.getBeginTime().nsec);
      stream.last_s = SecondsFromStamp(view.getEndTime().sec, view.getEndTime().nsec);
    }
    summary.streams.push_back(stream);
    if (topic_types.count("sensor_msgs/LaserScan") == 0) continue;
    for (const rosbag::MessageInstance& m : view) {
      const auto scan = m.instantiate<sensor_msgs::LaserScan>();
      if (!scan) continue;
      summary.lasers.push_back({topic, scan->header.frame_id, scan->ranges.size(), static_cast<double>(scan->angle_min),
                                static_cast<double>(scan->angle_increment), static_cast<double>(scan->range_min),
                                static_cast<double>(scan->range_max)});
      break;
    }
  }
  return summary;
}

}  // namespace

Result<LogSummary> SummarizeRosBag(const std::string& path) {
  try {
    LogSummary summary;
    // The rosbag library reads outside its buffers on some corrupt bags; see fault_guard.h.
    const int fault = RunGuardedAgainstFaults([&] { summary = Summarize(path); });
    if (fault != 0) {
      return InputError{
          path, 0,
          "the bag is corrupt: reading it failed (signal " + std::to_string(fault) + " in the rosbag library)"};
    }
    return summary;
  } catch (const rosbag::BagUnindexedException&) {
    return InputError{path, 0, "bag is not indexed (an interrupted recording?): run `rosbag reindex` on it"};
  } catch (const std::exception& e) {
    return InputError{path, 0, std::string("cannot read the bag: ") + e.what()};
  }
}

}  // namespace contextslam::frontend
