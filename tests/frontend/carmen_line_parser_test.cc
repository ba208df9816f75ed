#include "frontend/carmen_line_parser.h"

#include <limits>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace contextslam::frontend {
namespace {

using ::testing::HasSubstr;

// Parses a line that must be good.
ParsedLine Good(const std::string& line, const LaserReadingOptions& options = {}) {
  auto result = ParseCarmenLine(line, options);
  if (auto* reason = std::get_if<std::string>(&result)) {
    ADD_FAILURE() << "'" << line << "' rejected: " << *reason;
    return {};
  }
  return std::get<ParsedLine>(result);
}

// The reason a line that must be bad is rejected for.
std::string Bad(const std::string& line) {
  auto result = ParseCarmenLine(line, {});
  if (auto* reason = std::get_if<std::string>(&result)) return *reason;
  ADD_FAILURE() << "'" << line << "' was accepted";
  return "";
}

TEST(CarmenLineParserTest, ReadsOdometry) {
  const ParsedLine p = Good("ODOM 1.5 -2 0.25 0.3 -0.1 0 976052857.337284 nohost 976052857.34");
  ASSERT_EQ(p.kind, ParsedLine::Kind::kMessage);
  const auto& m = std::get<CarmenOdometry>(p.message);
  EXPECT_DOUBLE_EQ(m.odometry.pose.x_m, 1.5);
  EXPECT_DOUBLE_EQ(m.odometry.pose.y_m, -2.0);
  EXPECT_DOUBLE_EQ(m.odometry.pose.theta_rad, 0.25);
  EXPECT_DOUBLE_EQ(m.odometry.tv_mps, 0.3);
  EXPECT_DOUBLE_EQ(m.odometry.rv_radps, -0.1);
  EXPECT_DOUBLE_EQ(m.stamp.timestamp_s, 976052857.337284);
  EXPECT_DOUBLE_EQ(m.odometry.timestamp_s, 976052857.337284);
  EXPECT_EQ(m.stamp.host, "nohost");
}

TEST(CarmenLineParserTest, FlaserBeamsSpanTheFrontHalfPlane) {
  LaserReadingOptions options;
  options.max_range_m = 40.0;
  const ParsedLine p = Good("FLASER 4 1 2 81.83 4 0.5 0.5 0.1 0.4 0.4 0.2 10.5 h 10.6", options);
  const auto& m = std::get<CarmenLaser>(p.message);
  EXPECT_EQ(m.type, LaserMessageType::kFlaser);
  ASSERT_EQ(m.scan.size(), 4u);
  // Beam i at -90° + i·180°/N.
  EXPECT_DOUBLE_EQ(m.scan.BeamAngle(0), -M_PI / 2.0);
  EXPECT_DOUBLE_EQ(m.scan.BeamAngle(2), 0.0);
  EXPECT_DOUBLE_EQ(m.scan.BeamAngle(3), M_PI / 4.0);
  EXPECT_FALSE(m.scan.IsNoReturn(1));
  EXPECT_TRUE(m.scan.IsNoReturn(2));  // 81.83 is Intel's no-return value
  // The odom fields are the robot pose; the laser sits at the robot's origin.
  EXPECT_DOUBLE_EQ(m.robot_pose.x_m, 0.4);
  EXPECT_DOUBLE_EQ(m.robot_pose.theta_rad, 0.2);
  EXPECT_DOUBLE_EQ(m.recorded_laser_pose.x_m, 0.5);
  EXPECT_DOUBLE_EQ(m.scan.laser_offset.x_m, 0.0);
  EXPECT_DOUBLE_EQ(m.scan.timestamp_s, 10.5);
}

TEST(CarmenLineParserTest, RearLaserLooksBackwards) {
  const ParsedLine p = Good("RLASER 2 1 2 0 0 0 0 0 0 1 h 1");
  const auto& m = std::get<CarmenLaser>(p.message);
  EXPECT_EQ(m.type, LaserMessageType::kRlaser);
  EXPECT_NEAR(std::abs(m.scan.laser_offset.theta_rad), M_PI, 1e-12);
}

TEST(CarmenLineParserTest, RobotLaserGivesTheLaserOffsetOnTheRobot) {
  // Robot at (1, 1) facing +y; laser pose (1, 1.2) facing +y: the laser is 0.2 m ahead.
  const ParsedLine p = Good(
      "ROBOTLASER1 0 -1.5708 3.1416 1.5708 30 0.01 0 3 1 2 3 0 "
      "1 1.2 1.5707963267948966 1 1 1.5707963267948966 0.1 0 0.5 0.3 1.2 100 h 100.01");
  const auto& m = std::get<CarmenLaser>(p.message);
  EXPECT_EQ(m.type, LaserMessageType::kRobotLaser1);
  EXPECT_NEAR(m.scan.laser_offset.x_m, 0.2, 1e-12);
  EXPECT_NEAR(m.scan.laser_offset.y_m, 0.0, 1e-12);
  EXPECT_NEAR(m.scan.laser_offset.theta_rad, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.scan.angle_min_rad, -1.5708);
  EXPECT_DOUBLE_EQ(m.scan.angle_increment_rad, 1.5708);
  // The message's own maximum range (30) is below the configured 40: it is the no-return mark.
  EXPECT_DOUBLE_EQ(m.scan.range_max_m, 30.0);
  EXPECT_DOUBLE_EQ(m.turn_axis, 1.2);
}

TEST(CarmenLineParserTest, RawLaserHasAnglesButNoPose) {
  const ParsedLine p = Good("RAWLASER3 0 -1 2 1 20 0.01 0 3 1 2 3 2 7 8 5 h 5");
  const auto& m = std::get<CarmenLaser>(p.message);
  EXPECT_EQ(m.type, LaserMessageType::kRawLaser);
  EXPECT_EQ(m.raw_laser_id, 3);
  EXPECT_EQ(m.remissions, (std::vector<float>{7.0f, 8.0f}));
  EXPECT_DOUBLE_EQ(m.scan.BeamAngle(2), 1.0);
}

TEST(CarmenLineParserTest, ReadsTruePoseContextAndParam) {
  const auto truth = std::get<CarmenTruePose>(Good("TRUEPOS 1 2 3 4 5 6 7 h 7").message);
  EXPECT_DOUBLE_EQ(truth.true_pose.y_m, 2.0);
  EXPECT_DOUBLE_EQ(truth.odom_pose.x_m, 4.0);

  const auto context =
      std::get<CarmenContext>(Good("CONTEXT 2 PASTA%20%26%20RICE 1.5 -0.5 2.7 TEA 2 0 1 12.5 h 12.5").message);
  ASSERT_EQ(context.observations.size(), 2u);
  EXPECT_EQ(context.observations[0].text, "PASTA & RICE");
  EXPECT_DOUBLE_EQ(context.observations[0].position_m.y(), -0.5);
  EXPECT_DOUBLE_EQ(context.observations[1].position_m.z(), 1.0);
  EXPECT_DOUBLE_EQ(context.observations[1].timestamp_s, 12.5);
  EXPECT_TRUE(std::get<CarmenContext>(Good("CONTEXT 0 3 h 3").message).observations.empty());

  const ParsedLine param = Good("PARAM robot_use_laser on 1071078718.46 merci 1071078718.46");
  EXPECT_EQ(param.kind, ParsedLine::Kind::kParam);
  EXPECT_EQ(param.param.name, "robot_use_laser");
  EXPECT_EQ(param.param.value, "on");
  EXPECT_EQ(param.param.trailing, "1071078718.46 merci 1071078718.46");
  EXPECT_EQ(Good("PARAM laser_front_laser_resolution 1.0").param.trailing, "");
  EXPECT_THAT(Bad("PARAM lonely"), HasSubstr("truncated"));
}

TEST(CarmenLineParserTest, ClassifiesCommentsBlanksAndUnusedTypes) {
  EXPECT_EQ(Good("# a comment").kind, ParsedLine::Kind::kComment);
  EXPECT_EQ(Good("   ").kind, ParsedLine::Kind::kBlank);
  EXPECT_EQ(Good("").kind, ParsedLine::Kind::kBlank);
  const ParsedLine sonar = Good("SONAR 16 0.1 0.2 whatever follows");
  EXPECT_EQ(sonar.kind, ParsedLine::Kind::kUnusedType);
  EXPECT_EQ(sonar.name, "SONAR");
  EXPECT_EQ(Good("NEFF 23.5").kind, ParsedLine::Kind::kUnusedType);
  EXPECT_EQ(Good("ODOM 0 0 0 0 0 0 1 h 1\r").kind, ParsedLine::Kind::kMessage);
}

TEST(CarmenLineParserTest, RejectsTruncatedLines) {
  EXPECT_THAT(Bad("ODOM 0 0 0 0 0 0 1 h"), HasSubstr("truncated"));
  EXPECT_THAT(Bad("FLASER 3 1 2 3 0 0 0 0 0 0 1 h"), HasSubstr("truncated"));
  EXPECT_THAT(Bad("FLASER"), HasSubstr("truncated"));
}

TEST(CarmenLineParserTest, RejectsWrongAndAbsurdReadingCounts) {
  // Says 3 readings but holds 4: one field too many.
  EXPECT_THAT(Bad("FLASER 3 1 2 3 4 0 0 0 0 0 0 1 h 1"), HasSubstr("reading count does not match"));
  // Says 5 but holds 3: the poses are eaten as readings and the line runs short.
  EXPECT_THAT(Bad("FLASER 5 1 2 3 0 0 0 0 0 0 1 h 1"), HasSubstr("truncated"));
  EXPECT_THAT(Bad("FLASER 999999999 1 2 3"), HasSubstr("absurd"));
  EXPECT_THAT(Bad("FLASER -3 1 2 3"), HasSubstr("absurd"));
  EXPECT_THAT(Bad("FLASER 2.5 1 2 3"), HasSubstr("not an integer"));
  EXPECT_THAT(Bad("CONTEXT 1000000 a 1 2 3 1 h 1"), HasSubstr("absurd"));
}

TEST(CarmenLineParserTest, RejectsNonNumericFields) {
  EXPECT_THAT(Bad("ODOM 0 abc 0 0 0 0 1 h 1"), HasSubstr("not a number: 'abc'"));
  EXPECT_THAT(Bad("ODOM 0 0 0 0 0 0 1x h 1"), HasSubstr("ipc_timestamp"));
  EXPECT_THAT(Bad("FLASER 2 1 x 0 0 0 0 0 0 1 h 1"), HasSubstr("reading 1"));
}

TEST(CarmenLineParserTest, RejectsBadRanges) {
  EXPECT_THAT(Bad("FLASER 2 1 nan 0 0 0 0 0 0 1 h 1"), HasSubstr("finite, non-negative"));
  EXPECT_THAT(Bad("FLASER 2 inf 1 0 0 0 0 0 0 1 h 1"), HasSubstr("finite, non-negative"));
  EXPECT_THAT(Bad("FLASER 2 1 -0.5 0 0 0 0 0 0 1 h 1"), HasSubstr("finite, non-negative"));
  EXPECT_THAT(Bad("ODOM nan 0 0 0 0 0 1 h 1"), HasSubstr("not finite"));
}

TEST(CarmenLineParserTest, RejectsWordsThatAreNoMessageName) {
  EXPECT_THAT(Bad("flaser 2 1 1 0 0 0 0 0 0 1 h 1"), HasSubstr("not a CARMEN message name"));
  EXPECT_THAT(Bad("12.5 3 4"), HasSubstr("not a CARMEN message name"));
  EXPECT_THAT(Bad("ODOM-X 1 2"), HasSubstr("not a CARMEN message name"));
}

TEST(CarmenLineParserTest, RejectsBinaryData) {
  EXPECT_THAT(Bad(std::string("ODOM \x01\x02\x03")), HasSubstr("binary"));
}

TEST(CarmenLineParserTest, RejectsBadContextEscapes) {
  EXPECT_THAT(Bad("CONTEXT 1 TE%2 1 2 3 1 h 1"), HasSubstr("%-escape"));
}

// The no-return value of a log whose lasers carry no maximum: the value that is most often a
// scan's largest, if it is in enough scans and nothing much lies beyond it.
TEST(CarmenLineParserTest, DetectsTheValueALogWritesForAMissingReturn) {
  auto detect = [](const std::vector<std::vector<float>>& scans) {
    std::vector<const std::vector<float>*> pointers;
    for (const auto& s : scans) pointers.push_back(&s);
    return DetectNoReturnRange(pointers);
  };
  const double inf = std::numeric_limits<double>::infinity();
  // A 50 m code in 10 of 100 scans, real returns up to 49 m in the rest.
  std::vector<std::vector<float>> coded;
  for (int i = 0; i < 100; ++i) coded.push_back({1.0f, 20.0f + 0.29f * i, i % 10 == 0 ? 50.0f : 3.0f});
  EXPECT_EQ(detect(coded), 50.0f);
  // The same in only 4 of 100 scans is too rare to be a code: every reading is a return.
  std::vector<std::vector<float>> rare = coded;
  for (int i = 0; i < 100; ++i) rare[i][2] = i % 25 == 0 ? 50.0f : 3.0f;
  EXPECT_EQ(detect(rare), inf);
  // A robot standing still repeats its largest reading (7.23 m in 60 of 100 scans), but the other
  // scans read farther: not a code.
  std::vector<std::vector<float>> still;
  for (int i = 0; i < 100; ++i) still.push_back({1.0f, i < 60 ? 7.23f : 8.0f + 0.1f * i});
  EXPECT_EQ(detect(still), inf);
  EXPECT_EQ(detect({}), inf);
}

// A line cut short inside its first word is truncated, not a message of an unknown type that
// the reader would skip without a word.
TEST(CarmenLineParserTest, AMessageNameCutShortIsATruncatedLine) {
  EXPECT_THAT(Bad("FLA"), HasSubstr("start of FLASER: the line is truncated"));
  EXPECT_THAT(Bad("OD"), HasSubstr("start of ODOM"));
  EXPECT_THAT(Bad("ROBOTLAS"), HasSubstr("start of ROBOTLASER1"));
  EXPECT_EQ(Good("SONAR 1 2 3").kind, ParsedLine::Kind::kUnusedType);
}

// Numbers no log can hold are corrupt fields: each would otherwise size a map or a time step.
TEST(CarmenLineParserTest, RejectsImplausibleMagnitudes) {
  Good("ODOM 1e6 0 0 0 0 0 1 h 1");  // 1000 km is the bound
  EXPECT_THAT(Bad("ODOM 1e7 0 0 0 0 0 1 h 1"), HasSubstr("(x y theta) '1e7' is implausible"));
  EXPECT_THAT(Bad("ODOM 0 -2147483648 0 0 0 0 1 h 1"), HasSubstr("implausible"));
  EXPECT_THAT(Bad("ODOM 0 0 1e308 0 0 0 1 h 1"), HasSubstr("implausible"));
  EXPECT_THAT(Bad("ODOM 0 0 0 0 0 0 1e300 h 1"), HasSubstr("ipc_timestamp"));
  EXPECT_THAT(Bad("FLASER 2 1 1e30 0 0 0 0 0 0 1 h 1"), HasSubstr("up to 100000"));
  EXPECT_THAT(Bad("FLASER 2 1 1 0 0 0 1e30 0 0 1 h 1"), HasSubstr("implausible"));
  EXPECT_THAT(Bad("CONTEXT 1 AISLE 1e30 0 0 1 h 1"), HasSubstr("(x) '1e30' is implausible"));
  // ROBOTLASER1: angular resolution, maximum range, laser mounting.
  const std::string tail = " 0 0 0 0 0 0 0 0 0 0 0 1 h 1";
  EXPECT_THAT(Bad("ROBOTLASER1 0 -1.57 3.14 1e308 80 0.01 0 2 1 1 0" + tail), HasSubstr("angular_resolution"));
  std::string hundred_ranges;
  for (int i = 0; i < 100; ++i) hundred_ranges += "1 ";
  EXPECT_THAT(Bad("ROBOTLASER1 0 -1.57 3.14 0.1 80 0.01 0 100 " + hundred_ranges + "0" + tail),
              HasSubstr("span more than a full turn"));
  EXPECT_THAT(Bad("ROBOTLASER1 0 -1.57 3.14 0.01 1e300 0.01 0 2 1 1 0" + tail), HasSubstr("maximum_range"));
  EXPECT_THAT(Bad("ROBOTLASER1 0 -1.57 3.14 0.01 80 0.01 0 2 1 1 0 1e5 0 0 0 0 0 0 0 0 0 0 1 h 1"),
              HasSubstr("implausible for a laser on the robot"));
  Good("ROBOTLASER1 0 -1.57 3.14 0.01 80 0.01 0 2 1 1 0 0.1 0 0 0 0 0 0 0 0 0 0 1 h 1");
}

// A corrupt token of a megabyte is quoted cut, not whole.
TEST(CarmenLineParserTest, QuotesLongTokensCut) {
  const std::string token(1 << 20, '7');
  const std::string reason = Bad("ODOM " + token + "x 0 0 0 0 0 1 h 1");
  EXPECT_THAT(reason, HasSubstr("(1048577 characters)"));
  EXPECT_LT(reason.size(), 300u);
}

}  // namespace
}  // namespace contextslam::frontend
