#include "frontend/carmen_log_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace contextslam::frontend {
namespace {

using ::testing::HasSubstr;

std::string Odom(double x, double t) {
  return "ODOM " + std::to_string(x) + " 0 0 0 0 0 " + std::to_string(t) + " h " + std::to_string(t) + "\n";
}
std::string Flaser(double t) {
  return "FLASER 2 1 2 0 0 0 0 0 0 " + std::to_string(t) + " h " + std::to_string(t) + "\n";
}

std::vector<double> Times(const CarmenLog& log) {
  std::vector<double> times;
  for (const auto& m : log.messages) times.push_back(MessageTime(m));
  return times;
}

TEST(CarmenLogReaderTest, PutsMessagesInTimeOrderAndCountsBackwardJumps) {
  // Like Intel: the second scan is stamped before the first; like FR079: a scan stamped before
  // the ODOM line above it.
  const std::string text = Odom(0, 1.0) + Flaser(2.0) + Flaser(1.5) + Odom(1, 3.0) + Flaser(2.9);
  auto log = ParseCarmenLog(text, "t.log", {});
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  EXPECT_EQ(Times(log.value()), (std::vector<double>{1.0, 1.5, 2.0, 2.9, 3.0}));
  EXPECT_EQ(log.value().report.backward_jumps.at("FLASER"), 1u);
  EXPECT_NEAR(log.value().report.max_backward_jump_s.at("FLASER"), 0.5, 1e-9);
  EXPECT_EQ(log.value().report.backward_jumps.count("ODOM"), 0u);
  EXPECT_EQ(log.value().report.message_counts.at("FLASER"), 3u);
  EXPECT_EQ(log.value().report.message_counts.at("ODOM"), 2u);
  EXPECT_EQ(log.value().report.reordered_messages, 4u);
}

TEST(CarmenLogReaderTest, KeepsTiesInFileOrder) {
  const std::string text = Odom(5, 1.0) + Flaser(1.0) + Odom(6, 1.0);
  auto log = ParseCarmenLog(text, "t.log", {});
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(MessageName(log.value().messages[1]), "FLASER");
  EXPECT_DOUBLE_EQ(std::get<CarmenOdometry>(log.value().messages[2]).odometry.pose.x_m, 6.0);
}

TEST(CarmenLogReaderTest, FileOrderKeepsTheFileOrder) {
  CarmenReadOptions options;
  options.file_order = true;
  auto log = ParseCarmenLog(Flaser(2.0) + Flaser(1.5), "t.log", options);
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(Times(log.value()), (std::vector<double>{2.0, 1.5}));
  EXPECT_EQ(log.value().report.backward_jumps.at("FLASER"), 1u);
}

TEST(CarmenLogReaderTest, StrictRejectsAnyBackwardJump) {
  CarmenReadOptions options;
  options.strict = true;
  auto log = ParseCarmenLog(Flaser(2.0) + Flaser(1.5), "t.log", options);
  ASSERT_FALSE(log.ok());
  EXPECT_EQ(log.error().line, 2u);
  EXPECT_THAT(log.error().reason, HasSubstr("goes back by 0.500 s"));
  // A scan stamped before an ODOM line is no backward jump of either stream.
  EXPECT_TRUE(ParseCarmenLog(Odom(0, 2.0) + Flaser(1.9), "t.log", options).ok());
}

TEST(CarmenLogReaderTest, LineOlderThanTheWindowIsBad) {
  const std::string text = Flaser(10.0) + Flaser(7.5) + Flaser(11.0);
  auto strict = ParseCarmenLog(text, "w.log", {});
  ASSERT_FALSE(strict.ok());
  EXPECT_EQ(strict.error().ToString().rfind("w.log:2: ", 0), 0u) << strict.error().ToString();
  EXPECT_THAT(strict.error().reason, HasSubstr("reorder window"));

  CarmenReadOptions lenient;
  lenient.skip_bad_lines = true;
  auto log = ParseCarmenLog(text, "w.log", lenient);
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(Times(log.value()), (std::vector<double>{10.0, 11.0}));
  ASSERT_EQ(log.value().report.bad_lines.size(), 1u);
  EXPECT_EQ(log.value().report.bad_lines[0].line, 2u);

  CarmenReadOptions wide;
  wide.reorder_window_s = 3.0;
  EXPECT_TRUE(ParseCarmenLog(text, "w.log", wide).ok());
}

TEST(CarmenLogReaderTest, StopsAtTheFirstBadLineWithItsNumber) {
  const std::string text = "# header\n" + Odom(0, 1) + "FLASER 2 1 nan 0 0 0 0 0 0 2 h 2\n" + Odom(1, 3);
  auto log = ParseCarmenLog(text, "bad.log", {});
  ASSERT_FALSE(log.ok());
  EXPECT_EQ(log.error().file, "bad.log");
  EXPECT_EQ(log.error().line, 3u);
  EXPECT_THAT(log.error().ToString(), HasSubstr("bad.log:3: FLASER reading 1 is 'nan'"));
}

TEST(CarmenLogReaderTest, SkipBadLinesCountsAndListsThem) {
  CarmenReadOptions options;
  options.skip_bad_lines = true;
  const std::string text =
      Odom(0, 1) + "FLASER 2 1\n" + "garbage here\n" + Flaser(2) + "SONAR 1 2 3\n" + "SONAR 4\n" + "NEFF 12\n";
  auto log = ParseCarmenLog(text, "t.log", options);
  ASSERT_TRUE(log.ok());
  const CarmenReadReport& r = log.value().report;
  ASSERT_EQ(r.bad_lines.size(), 2u);
  EXPECT_EQ(r.bad_lines[0].line, 2u);
  EXPECT_EQ(r.bad_lines[1].line, 3u);
  EXPECT_THAT(r.bad_lines[1].reason, HasSubstr("not a CARMEN message name"));
  EXPECT_EQ(r.skipped_types.at("SONAR"), 2u);
  EXPECT_EQ(r.skipped_types.at("NEFF"), 1u);
  EXPECT_EQ(log.value().messages.size(), 2u);
}

TEST(CarmenLogReaderTest, InterpolatesRawLaserPosesFromOdometry) {
  const std::string text = Odom(0, 1.0) + "RAWLASER1 0 -1 2 1 20 0.01 0 3 1 2 3 0 1.25 h 1.25\n" + Odom(2, 2.0) +
                           "RAWLASER1 0 -1 2 1 20 0.01 0 3 1 2 3 0 5 h 5\n";
  auto log = ParseCarmenLog(text, "t.log", {});
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  const auto& first = std::get<CarmenLaser>(log.value().messages[1]);
  EXPECT_NEAR(first.robot_pose.x_m, 0.5, 1e-12);  // a quarter of the way from 0 to 2
  const auto& last = std::get<CarmenLaser>(log.value().messages[3]);
  EXPECT_NEAR(last.robot_pose.x_m, 2.0, 1e-12);  // after the last ODOM: held
  EXPECT_FALSE(ParseCarmenLog("RAWLASER1 0 -1 2 1 20 0.01 0 3 1 2 3 0 5 h 5\n", "t.log", {}).ok());
}

TEST(CarmenLogReaderTest, RejectsEmptyBinaryAndMessagelessInput) {
  EXPECT_THAT(ParseCarmenLog("", "e.log", {}).error().ToString(), HasSubstr("e.log: file is empty"));
  EXPECT_THAT(ParseCarmenLog(std::string("ODOM\0\x01", 6), "b.log", {}).error().reason, HasSubstr("binary"));
  EXPECT_THAT(ParseCarmenLog("# only\n# comments\n", "c.log", {}).error().reason, HasSubstr("holds no"));
  CarmenReadOptions lenient;
  lenient.skip_bad_lines = true;
  EXPECT_THAT(ParseCarmenLog("x y\nz\n", "g.log", lenient).error().reason, HasSubstr("every message line is bad"));
}

TEST(CarmenLogReaderTest, ReadsPlainAndGzipFilesAndReportsMissingOnes) {
  testing::TempDir dir;
  const std::string text = Odom(0, 1) + Flaser(2);
  const std::string plain = dir.Write("plain.log", text);
  auto log = ReadCarmenLog(plain, {});
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(log.value().messages.size(), 2u);

  auto missing = ReadCarmenLog(dir.File("nope.log"), {});
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().ToString(), dir.File("nope.log") + ": no such file");
  EXPECT_FALSE(ReadCarmenLog(dir.path().string(), {}).ok());

  // A binary file that is not gzip (a PNG header).
  const std::string binary = dir.Write("image.log", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  EXPECT_THAT(ReadCarmenLog(binary, {}).error().reason, HasSubstr("binary"));
}

// Real returns beyond 40 m stay returns where the log says they are: a ROBOTLASER1 line by its
// own maximum range, FLASER lines by the value the log writes for a missing return. A maximum
// range given in the options overrides both.
TEST(CarmenLogReaderTest, KeepsReturnsBeyondFortyMetresWhereTheLogSaysTheyAreReal) {
  std::string text;
  for (int i = 0; i < 20; ++i) {
    const std::string t = std::to_string(1.0 + i);
    text += "FLASER 3 2.5 " + std::string(i % 2 == 0 ? "81.83" : "3.1") + " 55.2 0 0 0 0 0 0 " + t + " h " + t + "\n";
  }
  text +=
      "ROBOTLASER1 0 -1.5708 3.1416 1.5708 81.9 0.01 0 3 65.0 81.91 2.0 0 "
      "0 0 0 0 0 0 0 0 0.5 0.3 1.2 30 h 30\n";
  auto log = ParseCarmenLog(text, "t.log", {});
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  const auto& flaser = std::get<CarmenLaser>(log.value().messages.front()).scan;
  EXPECT_DOUBLE_EQ(flaser.range_max_m, 81.83f);
  EXPECT_TRUE(flaser.IsNoReturn(1));   // 81.83
  EXPECT_FALSE(flaser.IsNoReturn(2));  // 55.2 m: a wall far down a corridor
  const auto& robot_laser = std::get<CarmenLaser>(log.value().messages.back()).scan;
  EXPECT_FALSE(robot_laser.IsNoReturn(0));  // 65 m, under the line's 81.9 m
  EXPECT_TRUE(robot_laser.IsNoReturn(1));   // 81.91
  CarmenReadOptions forty;
  forty.laser.max_range_m = 40.0;
  auto capped = ParseCarmenLog(text, "t.log", forty);
  ASSERT_TRUE(capped.ok());
  EXPECT_TRUE(std::get<CarmenLaser>(capped.value().messages.front()).scan.IsNoReturn(2));
  EXPECT_TRUE(std::get<CarmenLaser>(capped.value().messages.back()).scan.IsNoReturn(0));
}

// A pose that jumps farther than a robot moves between two readings is a corrupt line, named by
// its number; skipped, the next pose is compared with the last one kept.
TEST(CarmenLogReaderTest, AnOdometryJumpIsABadLine) {
  const std::string text = Odom(0, 1) + Odom(0.1, 2) + Odom(1e6, 3) + Odom(0.2, 4);
  auto log = ParseCarmenLog(text, "jump.log", {});
  ASSERT_FALSE(log.ok());
  EXPECT_EQ(log.error().line, 3u);
  EXPECT_THAT(log.error().reason,
              HasSubstr("ODOM odometry pose jumps 1e+06 m from the previous one, beyond the 10.000 m"));

  CarmenReadOptions skip;
  skip.skip_bad_lines = true;
  auto skipped = ParseCarmenLog(text, "jump.log", skip);
  ASSERT_TRUE(skipped.ok());
  ASSERT_EQ(skipped.value().report.bad_lines.size(), 1u);
  EXPECT_EQ(skipped.value().report.bad_lines[0].line, 3u);
  EXPECT_EQ(skipped.value().messages.size(), 3u);

  // The bound is a setting; each message type is compared with its own previous pose.
  CarmenReadOptions wide;
  wide.max_odometry_jump_m = 2e6;
  EXPECT_TRUE(ParseCarmenLog(text, "jump.log", wide).ok());
  EXPECT_TRUE(ParseCarmenLog(Odom(0, 1) + "FLASER 2 1 2 0 0 0 8 0 0 2 h 2\n" + Odom(0.1, 3), "two.log", {}).ok());
}

// Old Mac line ends (a lone '\r') end lines: such a file is not one long line.
TEST(CarmenLogReaderTest, ReadsCarriageReturnLineEnds) {
  std::string text = Odom(0, 1) + Odom(0.1, 2);
  for (char& c : text) c = c == '\n' ? '\r' : c;
  auto log = ParseCarmenLog(text, "mac.log", {});
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  EXPECT_EQ(log.value().messages.size(), 2u);
}

}  // namespace
}  // namespace contextslam::frontend
