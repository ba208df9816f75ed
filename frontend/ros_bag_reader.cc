#include "frontend/ros_bag_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <unordered_map>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include "frontend/fault_guard.h"
#include "frontend/odometry_track.h"
#include "frontend/permutation.h"
#include "frontend/ros_bag_messages.h"
#include "frontend/ros_bag_support.h"
#include "frontend/ros_bag_topics.h"
#include "frontend/ros_conversions.h"

namespace contextslam::frontend {
namespace ros_bag {
namespace {

// A laser message before its poses are known.
struct PendingLaser {
  std::size_t message = 0;  // index in the log's messages
  std::string frame;
};

int TieRank(const CarmenMessage& message) {
  if (std::holds_alternative<CarmenOdometry>(message)) return 0;
  if (std::holds_alternative<CarmenTruePose>(message)) return 1;
  if (std::holds_alternative<CarmenLaser>(message)) return 2;
  return 3;
}

// Puts the log's messages in time order, as ParseCarmenLog does: a message older than the newest
// before it by more than the window is an error (or with strict, any backward step of its
// stream).
void OrderByTime(CarmenLog& log, const std::vector<std::string>& topics, const CarmenReadOptions& options) {
  CarmenReadReport& report = log.report;
  std::map<std::string, double> last_time_by_name;
  double newest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < log.messages.size(); ++i) {
    const double time = MessageTime(log.messages[i]);
    const std::string name = MessageName(log.messages[i]);
    ++report.message_counts[name];
    if (!options.file_order && time < newest - options.reorder_window_s) {
      throw BagError{At(topics[i], time) + "stamped " + SecondsToTheMillisecond(newest - time) +
                     " s before an earlier message, beyond the " + SecondsToTheMillisecond(options.reorder_window_s) +
                     " s reorder window"};
    }
    const auto last = last_time_by_name.find(name);
    if (last != last_time_by_name.end() && time < last->second) {
      if (options.strict) {
        throw BagError{At(topics[i], time) + "stamp goes back by " + SecondsToTheMillisecond(last->second - time) +
                       " s (--strict)"};
      }
      ++report.backward_jumps[name];
      double& largest = report.max_backward_jump_s[name];
      largest = std::max(largest, last->second - time);
    }
    last_time_by_name[name] = time;
    newest = std::max(newest, time);
  }
  if (options.file_order) return;
  std::vector<std::size_t> order(log.messages.size());
  std::iota(order.begin(), order.end(), 0);
  // A bag keeps no order between topics at equal record times, so ties go by kind: odometry,
  // ground truth, scan, context (a scan then sees the odometry of its own time, as a CARMEN
  // log written by contextslam lists them).
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ta = MessageTime(log.messages[a]), tb = MessageTime(log.messages[b]);
    if (ta != tb) return ta < tb;
    return TieRank(log.messages[a]) < TieRank(log.messages[b]);
  });
  for (std::size_t i = 0; i < order.size(); ++i) report.reordered_messages += order[i] != i;
  ApplyPermutation(order, log.messages);
}

template <typename T>
boost::shared_ptr<T> Instantiate(const rosbag::MessageInstance& m, const char* type) {
  boost::shared_ptr<T> message = m.instantiate<T>();
  if (!message) {
    throw BagError{At(m.getTopic(), Seconds(m.getTime())) + "holds " + m.getDataType() + ", not " + type};
  }
  return message;
}

// What the reader is after in a bag.
struct Wanted {
  ChosenTopics topics;
  std::vector<std::string> all;  // every topic to read, transforms included
  std::string odom_frame, base_frame;
};

// The messages of one span of the bag's record times, in the bag's order.
struct Slice {
  std::vector<CarmenMessage> messages;
  std::vector<std::string> topics;             // per message, for errors
  std::vector<PendingLaser> lasers;            // indices into 'messages'
  std::vector<std::size_t> odometry_messages;  // indices into 'messages'
  struct Mounting {
    geometry_msgs::TransformStamped transform;
    bool is_static = false;
  };
  std::vector<Mounting> mountings;                    // in the bag's order
  std::vector<std::pair<double, Pose2>> tf_odometry;  // odom -> base by stamp, in order
  std::size_t read = 0;                               // messages read
};

void AddMessage(Slice& slice, CarmenMessage message, const std::string& topic) {
  slice.messages.push_back(std::move(message));
  slice.topics.push_back(topic);
}

// The transforms of one /tf or /tf_static message: mountings, and the odometry.
void ReadTransforms(const rosbag::MessageInstance& m, const Wanted& wanted, Slice& slice) {
  const auto tf = Instantiate<tf2_msgs::TFMessage>(m, kTfType);
  for (const auto& t : tf->transforms) {
    const bool is_odometry =
        Frame(t.header.frame_id) == wanted.odom_frame && Frame(t.child_frame_id) == wanted.base_frame;
    if (!is_odometry) {
      slice.mountings.push_back({t, m.getTopic() == kTfStaticTopic});
    } else if (!wanted.topics.odom.empty()) {
      slice.tf_odometry.emplace_back(Seconds(t.header.stamp), PoseOf(t.transform));
    } else {
      CarmenOdometry odometry;
      odometry.stamp = StampOf(m, Seconds(t.header.stamp));
      odometry.odometry.timestamp_s = odometry.stamp.timestamp_s;
      odometry.odometry.pose = PoseOf(t.transform);
      slice.odometry_messages.push_back(slice.messages.size());
      AddMessage(slice, std::move(odometry), m.getTopic());
    }
  }
}

void ReadMessage(const rosbag::MessageInstance& m, const Wanted& wanted, const CarmenReadOptions& options,
                 Slice& slice) {
  const std::string& topic = m.getTopic();
  const ChosenTopics& chosen = wanted.topics;
  if (topic == kTfTopic || topic == kTfStaticTopic) {
    ReadTransforms(m, wanted, slice);
  } else if (topic == chosen.scan) {
    const auto scan = Instantiate<sensor_msgs::LaserScan>(m, kLaserScanType);
    if (scan->ranges.empty()) throw BagError{At(topic, Seconds(scan->header.stamp)) + "scan has no ranges"};
    CarmenLaser laser = LaserOf(*scan, StampOf(m, Seconds(scan->header.stamp)), options);
    ReadLaserConstants(m, laser);
    slice.lasers.push_back({slice.messages.size(), Frame(scan->header.frame_id)});
    AddMessage(slice, std::move(laser), topic);
  } else if (topic == chosen.odom || topic == chosen.truth) {
    const auto odom = Instantiate<nav_msgs::Odometry>(m, kOdometryType);
    const MessageStamp stamp = StampOf(m, Seconds(odom->header.stamp));
    if (topic == chosen.odom) {
      CarmenOdometry odometry;
      odometry.stamp = stamp;
      odometry.odometry = {stamp.timestamp_s, PoseOf(odom->pose.pose), odom->twist.twist.linear.x,
                           odom->twist.twist.angular.z};
      slice.odometry_messages.push_back(slice.messages.size());
      AddMessage(slice, std::move(odometry), topic);
    } else {
      CarmenTruePose truth;
      truth.stamp = stamp;
      truth.true_pose = PoseOf(odom->pose.pose);
      AddMessage(slice, std::move(truth), topic);
    }
  } else if (topic == chosen.context) {
    const auto text = Instantiate<std_msgs::String>(m, kStringType);
    AddMessage(slice, ContextOf(text->data, m, topic), topic);
  }
}

// Reads the messages recorded from 'begin' to 'end' (both included) from a bag handle of its own,
// so that slices decompress their chunks in parallel.
void ReadSlice(rosbag::Bag& bag, const Wanted& wanted, const CarmenReadOptions& options, ros::Time begin, ros::Time end,
               Slice& slice) {
  rosbag::View view(bag, rosbag::TopicQuery(wanted.all), begin, end);
  // One message per bag message, but for /tf when the odometry is a topic (Intel's /tf is two
  // thirds of the messages read); the array of messages is most of a log's memory.
  std::size_t expected = view.size();
  if (!wanted.topics.odom.empty()) {
    expected -= rosbag::View(bag, rosbag::TopicQuery(std::string(kTfTopic)), begin, end).size();
  }
  slice.messages.reserve(expected);
  slice.topics.reserve(expected);
  for (const rosbag::MessageInstance& m : view) {
    ++slice.read;
    try {
      ReadMessage(m, wanted, options, slice);
    } catch (const ros::Exception& e) {
      // A message whose bytes do not deserialize (a corrupt chunk, a wrong definition).
      throw BagError{At(m.getTopic(), Seconds(m.getTime())) + "cannot be read: " + e.what()};
    }
  }
}

// The error for a bag whose reading faulted with 'signal' in 'where'.
std::string CorruptBag(int signal, const std::string& where) {
  return "the bag is corrupt: reading " + where + " failed (signal " + std::to_string(signal) +
         " in the rosbag library)";
}

// How many slices a bag of 'messages' is read in: one per core up to two (chunks are
// decompressed one at a time, and bz2 takes most of the reading time).
std::size_t SliceCount(std::size_t messages) {
  if (messages < 10000) return 1;
  return std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 2);
}

// Reads the messages in 'count' slices of the record times from 'first' to 'last' (ns), at once.
std::vector<Slice> ReadInSlices(const std::string& path, const Wanted& wanted, const CarmenReadOptions& options,
                                std::uint64_t first, std::uint64_t last, std::size_t count) {
  // The record times split evenly; the slices are merged in order, so the result is the same
  // whatever their number.
  std::vector<Slice> slices(count);
  // Opened and closed here, one at a time: opening a bag loads its encryption plugin through
  // class_loader, whose registry is not thread-safe.
  std::vector<std::unique_ptr<rosbag::Bag>> bags;
  for (std::size_t i = 0; i < count; ++i) {
    const int fault = RunGuardedAgainstFaults([&] { bags.push_back(std::make_unique<rosbag::Bag>(path)); });
    if (fault != 0) throw BagError{CorruptBag(fault, "its index")};
  }
  std::vector<std::thread> workers;
  std::vector<std::exception_ptr> errors(count);
  std::vector<int> faults(count, 0);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t from = first + (last - first) / count * i + (i == 0 ? 0 : 1);
    const std::uint64_t to = i + 1 == count ? last : first + (last - first) / count * (i + 1);
    ros::Time begin, end;
    begin.fromNSec(from);
    end.fromNSec(to);
    workers.emplace_back([&, i, begin, end] {
      try {
        faults[i] = RunGuardedAgainstFaults([&] { ReadSlice(*bags[i], wanted, options, begin, end, slices[i]); });
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
  }
  for (auto& worker : workers) worker.join();
  for (std::size_t i = 0; i < count; ++i) {
    if (faults[i] != 0) {
      // Abandoned mid-read: their state is unknown, so they are neither used nor destroyed.
      for (auto& bag : bags) bag.release();
      throw BagError{CorruptBag(faults[i], "its messages")};
    }
    if (errors[i]) std::rethrow_exception(errors[i]);
  }
  return slices;
}

// Gives each scan and TRUEPOS its odometry pose (the /tf transform at its stamp, else the odometry
// interpolated) and each scan its mounting; 'odometry_messages' and 'lasers' index 'log'.
void PlacePoses(const Wanted& wanted, const MountingTree& mounting,
                const std::unordered_map<double, Pose2>& tf_odometry, const std::vector<std::size_t>& odometry_messages,
                const std::vector<PendingLaser>& lasers, CarmenLog& log) {
  const ChosenTopics& chosen = wanted.topics;
  const std::string& odom_frame = wanted.odom_frame;
  const std::string& base_frame = wanted.base_frame;
  if (odometry_messages.empty()) {
    throw BagError{chosen.odom.empty() ? "no odometry: " + std::string(kTfTopic) + " has no transform " + odom_frame +
                                             " -> " + base_frame + " and the bag has no " + kOdometryType + " topic"
                                       : "topic " + chosen.odom + " holds no message"};
  }
  std::vector<Odometry> odometry;
  odometry.reserve(odometry_messages.size());
  for (const std::size_t i : odometry_messages) odometry.push_back(std::get<CarmenOdometry>(log.messages[i]).odometry);
  const OdometryTrack track(std::move(odometry));
  std::map<std::string, Pose2> offsets;
  for (const PendingLaser& pending : lasers) {
    auto& laser = std::get<CarmenLaser>(log.messages[pending.message]);
    auto offset = offsets.find(pending.frame);
    if (offset == offsets.end()) {
      const std::optional<Pose2> found =
          pending.frame.empty() ? std::optional<Pose2>(Pose2()) : mounting.Find(base_frame, pending.frame);
      if (!found) {
        throw BagError{At(chosen.scan, laser.stamp.timestamp_s) + "no transform from " + base_frame +
                       " to the scan's frame " + pending.frame + " on " + kTfStaticTopic + " or " + kTfTopic +
                       " (--base-frame)"};
      }
      offset = offsets.emplace(pending.frame, *found).first;
    }
    const Pose2& mount = offset->second;
    const bool no_offset = mount.x_m == 0.0 && mount.y_m == 0.0 && mount.theta_rad == 0.0;
    if (laser.type == LaserMessageType::kFlaser && !no_offset) {
      laser.type = LaserMessageType::kRobotLaser1;  // FLASER lines cannot say where the laser sits
    }
    laser.scan.laser_offset = mount;
    Odometry at_scan = track.At(laser.stamp.timestamp_s);
    if (const auto tf = tf_odometry.find(laser.stamp.timestamp_s); tf != tf_odometry.end()) at_scan.pose = tf->second;
    laser.robot_pose = at_scan.pose;
    laser.recorded_laser_pose = no_offset ? at_scan.pose : at_scan.pose.Compose(mount);
    laser.laser_tv = at_scan.tv_mps;
    laser.laser_rv = at_scan.rv_radps;
  }
  for (auto& message : log.messages) {
    if (auto* truth = std::get_if<CarmenTruePose>(&message)) {
      const auto tf = tf_odometry.find(truth->stamp.timestamp_s);
      truth->odom_pose = tf != tf_odometry.end() ? tf->second : track.At(truth->stamp.timestamp_s).pose;
    }
  }
}

CarmenLog Read(const std::string& path, const CarmenReadOptions& options, const BagTopicOptions& topic_options) {
  Wanted wanted;
  std::uint64_t first = 0, last = 0;  // record times, nanoseconds
  std::size_t count = 1;              // slices
  const int index_fault = RunGuardedAgainstFaults([&] {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    BagTopics bag_topics;
    rosbag::View everything(bag);
    for (const rosbag::ConnectionInfo* c : everything.getConnections()) {
      bag_topics.types_by_topic[c->topic].insert(c->datatype);
    }
    wanted.topics = ChooseTopics(bag_topics, topic_options);
    const ChosenTopics& chosen = wanted.topics;
    wanted.all = {chosen.scan};
    for (const std::string* topic : {&chosen.odom, &chosen.context, &chosen.truth}) {
      if (!topic->empty()) wanted.all.push_back(*topic);
    }
    for (const char* tf_topic : {kTfTopic, kTfStaticTopic}) {
      if (bag_topics.Has(tf_topic)) wanted.all.emplace_back(tf_topic);
    }
    rosbag::View view(bag, rosbag::TopicQuery(wanted.all));
    if (view.size() > 0) {
      first = view.getBeginTime().toNSec();
      last = view.getEndTime().toNSec();
      count = SliceCount(view.size());
    }
  });
  if (index_fault != 0) throw BagError{CorruptBag(index_fault, "its index")};
  const ChosenTopics& chosen = wanted.topics;
  wanted.odom_frame = Frame(topic_options.odom_frame);
  wanted.base_frame = Frame(topic_options.base_frame);

  std::vector<Slice> slices = ReadInSlices(path, wanted, options, first, last, count);

  CarmenLog log;
  std::vector<std::string> message_topics;
  std::vector<PendingLaser> lasers;
  std::vector<std::size_t> odometry_messages;
  MountingTree mounting;
  std::unordered_map<double, Pose2> tf_odometry;  // first transform at each stamp
  std::size_t total = 0, read = 0;
  for (const Slice& slice : slices) total += slice.messages.size();
  log.messages.reserve(total);
  message_topics.reserve(total);
  for (Slice& slice : slices) {
    const std::size_t base = log.messages.size();
    for (PendingLaser& laser : slice.lasers) {
      laser.message += base;
      lasers.push_back(std::move(laser));
    }
    for (const std::size_t i : slice.odometry_messages) odometry_messages.push_back(base + i);
    for (const auto& m : slice.mountings) mounting.Add(m.transform, m.is_static);
    for (const auto& [stamp, pose] : slice.tf_odometry) tf_odometry.emplace(stamp, pose);
    std::move(slice.messages.begin(), slice.messages.end(), std::back_inserter(log.messages));
    std::move(slice.topics.begin(), slice.topics.end(), std::back_inserter(message_topics));
    read += slice.read;
    slice = Slice();
  }
  PlacePoses(wanted, mounting, tf_odometry, odometry_messages, lasers, log);
  if (lasers.empty()) throw BagError{"topic " + chosen.scan + " holds no message"};
  OrderByTime(log, message_topics, options);
  log.report.lines = read;
  return log;
}

}  // namespace
}  // namespace ros_bag

Result<CarmenLog> ReadRosBag(const std::string& path, const CarmenReadOptions& options, const BagTopicOptions& topics) {
  // The ROS libraries report every problem by exception; none leaves this function.
  try {
    return ros_bag::Read(path, options, topics);
  } catch (const ros_bag::BagError& e) {
    return InputError{path, 0, e.reason};
  } catch (const rosbag::BagUnindexedException&) {
    return InputError{path, 0, "bag is not indexed (an interrupted recording?): run `rosbag reindex` on it"};
  } catch (const std::exception& e) {
    return InputError{path, 0, std::string("cannot read the bag: ") + e.what()};
  }
}

}  // namespace contextslam::frontend
