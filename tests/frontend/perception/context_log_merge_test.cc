#include "frontend/perception/context_log_merge.h"

#include <gtest/gtest.h>

namespace contextslam::frontend::perception {
namespace {

CarmenOdometry Odometry(double t) {
  CarmenOdometry m;
  m.stamp = {t, "robot", t};
  m.odometry.timestamp_s = t;
  return m;
}

CarmenContext Context(double t, const std::string& text) {
  CarmenContext m;
  m.stamp = {t, "", t};
  m.observations.push_back({t, text, Eigen::Vector3d(1, 0, 0)});
  return m;
}

TEST(ContextLogMergeTest, PutsEachFrameBeforeTheFirstLaterMessage) {
  CarmenLog log;
  for (double t : {1.0, 2.0, 3.0}) log.messages.emplace_back(Odometry(t));
  MergeContextFrames(log, {Context(3.5, "LATE"), Context(0.5, "FIRST"), Context(2.0, "TWO"), Context(1.5, "MID")});
  const std::vector<double> times{0.5, 1.0, 1.5, 2.0, 2.0, 3.0, 3.5};
  ASSERT_EQ(log.messages.size(), times.size());
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_EQ(MessageTime(log.messages[i]), times[i]) << i;
  // A frame stamped like a message follows it.
  EXPECT_TRUE(std::holds_alternative<CarmenOdometry>(log.messages[3]));
  ASSERT_TRUE(std::holds_alternative<CarmenContext>(log.messages[4]));
  const auto& two = std::get<CarmenContext>(log.messages[4]);
  EXPECT_EQ(two.observations.at(0).text, "TWO");
  EXPECT_EQ(two.stamp.host, "robot");  // the log's host
  EXPECT_EQ(std::get<CarmenContext>(log.messages[6]).observations.at(0).text, "LATE");
}

}  // namespace
}  // namespace contextslam::frontend::perception
