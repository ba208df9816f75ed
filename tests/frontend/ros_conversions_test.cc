#include "frontend/ros_conversions.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "frontend/pose2.h"

namespace contextslam::frontend {
namespace {

TEST(RosConversionsTest, StampsAreTheShortestDecimalOfTheTime) {
  // The binary double of 976052857.337284 is 976052857.33728396892…; its stamp is the decimal.
  const RosStamp intel = StampFromSeconds(976052857.337284);
  EXPECT_EQ(intel.sec, 976052857u);
  EXPECT_EQ(intel.nsec, 337284000u);
  EXPECT_EQ(SecondsFromStamp(intel.sec, intel.nsec), 976052857.337284);
  const RosStamp zero = StampFromSeconds(0.0);
  EXPECT_EQ(zero.sec, 0u);
  EXPECT_EQ(zero.nsec, 0u);
  // More than nine decimals: rounded to the nanosecond, carrying into the seconds.
  const RosStamp carry = StampFromSeconds(2.9999999996);
  EXPECT_EQ(carry.sec, 3u);
  EXPECT_EQ(carry.nsec, 0u);
  const RosStamp sub = StampFromSeconds(3.3000000000000003);
  EXPECT_EQ(sub.sec, 3u);
  EXPECT_EQ(sub.nsec, 300000000u);
}

TEST(RosConversionsTest, SecondsAreCorrectlyRounded) {
  // ros::Time::toSec computes sec + 1e-9 * nsec, which is one unit in the last place off here.
  EXPECT_EQ(SecondsFromStamp(1211u, 530144000u), 1211.530144);
  EXPECT_EQ(SecondsFromStamp(976052857u, 337530000u), 976052857.33753);
  EXPECT_EQ(SecondsFromStamp(0u, 1u), 1e-9);
  // Every microsecond stamp survives the round trip.
  std::mt19937_64 random(3);
  for (int i = 0; i < 10000; ++i) {
    const double t = static_cast<double>(random() % 4000000000000000ull) * 1e-6;  // up to 4e9 s
    const double decimal = std::round(t * 1e6) / 1e6;
    const RosStamp stamp = StampFromSeconds(decimal);
    ASSERT_EQ(SecondsFromStamp(stamp.sec, stamp.nsec), decimal) << decimal;
  }
}

TEST(RosConversionsTest, FloatFieldsComeBackAsTheirDecimal) {
  EXPECT_EQ(DoubleFromFloatDecimal(-2.356f), -2.356);
  EXPECT_EQ(DoubleFromFloatDecimal(80.0f), 80.0);
  EXPECT_EQ(DoubleFromFloatDecimal(0.1f), 0.1);
  EXPECT_TRUE(std::isinf(DoubleFromFloatDecimal(std::numeric_limits<float>::infinity())));
}

TEST(RosConversionsTest, HeadingsSurviveTheQuaternionExactly) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int i = 0; i < 200000; ++i) {
    double yaw = NormalizeAngle(angle(random));
    if (i % 4 == 0) yaw *= 1e-4;  // small headings, where most odometry lives
    const PlanarQuaternion q = QuaternionFromYaw(yaw);
    ASSERT_EQ(YawFromQuaternion(0.0, 0.0, q.z, q.w), yaw) << yaw;
    ASSERT_NEAR(q.z * q.z + q.w * q.w, 1.0, 1e-15);
  }
  for (const double yaw : {0.0, M_PI, M_PI / 2, -M_PI / 2, 1e-300}) {
    const PlanarQuaternion q = QuaternionFromYaw(yaw);
    EXPECT_EQ(YawFromQuaternion(0.0, 0.0, q.z, q.w), yaw);
  }
}

TEST(RosConversionsTest, YawOfATiltedQuaternionIsItsHeading) {
  // 90° about z after a small roll: the heading is still 90°.
  const double roll = 0.05;
  const double cz = std::cos(M_PI / 4), sz = std::sin(M_PI / 4), cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  // q = q_z(90°) * q_x(roll)
  const double w = cz * cr, x = cz * sr, y = sz * sr, z = sz * cr;
  EXPECT_NEAR(YawFromQuaternion(x, y, z, w), M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace contextslam::frontend
