#include "frontend/perception/context_log_merge.h"

#include <gtest/gtest.h>

namespace contextslam::frontend::perception {
namespace {

CarmenContext Context(double t, const std::string& text) {
  CarmenContext m;
  m.stamp = {t, "", t};
  m.observations.push_back({t, text, Eigen::Vector3d(1, 0, 0)});
  return m;
}

std::string Merge(std::string_view log, std::vector<CarmenContext> frames) {
  std::string out;
  MergeContextLines(log, std::move(frames), [&](std::string_view piece) { out += piece; });
  return out;
}

// The first word of each line of 'text' (what the line is), and the stamp of CONTEXT lines.
std::vector<std::string> Kinds(const std::string& text) {
  std::vector<std::string> kinds;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    std::string kind = line.substr(0, line.find(' '));
    if (kind == "CONTEXT") kind += "@" + line.substr(line.rfind(' ') + 1) + "/" + line.substr(0, line.rfind(' '));
    kinds.push_back(kind);
    start = end + 1;
  }
  return kinds;
}

TEST(ContextLogMergeTest, PutsEachFrameBeforeTheFirstLaterLineAndKeepsEveryOtherLine) {
  const std::string log =
      "# recorded\n"
      "PARAM robot_front_laser_max 50\n"
      "ODOM 0 0 0 0 0 0 1 robot 1\n"
      "SONAR 2 1.5 2.5 2 robot 2\n"
      "\n"
      "ODOM 0 0 0 0 0 0 3 robot 3\n";
  const std::string merged =
      Merge(log, {Context(3.5, "LATE"), Context(0.5, "FIRST"), Context(2.0, "TWO"), Context(1.5, "MID")});
  const auto kinds = Kinds(merged);
  ASSERT_EQ(kinds.size(), 10u) << merged;
  EXPECT_EQ(kinds[0], "#");
  EXPECT_EQ(kinds[1], "PARAM");
  EXPECT_EQ(kinds[2].substr(0, 12), "CONTEXT@0.5/");
  EXPECT_EQ(kinds[3], "ODOM");
  EXPECT_EQ(kinds[4].substr(0, 12), "CONTEXT@1.5/");
  EXPECT_EQ(kinds[5], "SONAR");  // a type contextslam does not read keeps its place and its stamp
  EXPECT_EQ(kinds[6], "");       // stamped like the line before: after it, before the next later one
  EXPECT_EQ(kinds[7].substr(0, 10), "CONTEXT@2/");
  EXPECT_EQ(kinds[8], "ODOM");
  EXPECT_EQ(kinds[9].substr(0, 12), "CONTEXT@3.5/");
  EXPECT_NE(kinds[7].find("TWO"), std::string::npos);
  EXPECT_NE(kinds[7].find(" 2 robot"), std::string::npos);  // the log's host
  // Without the CONTEXT lines, the log is unchanged.
  std::string rest;
  std::size_t start = 0;
  while (start < merged.size()) {
    const std::size_t end = merged.find('\n', start);
    if (merged.compare(start, 8, "CONTEXT ") != 0) rest += merged.substr(start, end - start + 1);
    start = end + 1;
  }
  EXPECT_EQ(rest, log);
}

}  // namespace
}  // namespace contextslam::frontend::perception
