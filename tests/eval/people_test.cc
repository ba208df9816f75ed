#include "eval/people.h"

#include <cmath>

#include <gtest/gtest.h>

namespace contextslam::eval {
namespace {

TEST(PeopleTest, CircleMoverHasTwoLegsAcrossItsPath) {
  PersonPath p;
  p.type = PersonPath::Type::kCircle;
  p.center_m = {2.0, 3.0};
  p.radius_m = 1.0;
  p.speed_mps = 0.5;  // 0.5 rad/s on a 1 m circle
  const People people({p});
  // After pi seconds the body has turned pi/2: it is at (2, 4), walking towards -x.
  double heading = 0.0;
  const Eigen::Vector2d body = people.BodyPosition(0, M_PI, &heading);
  EXPECT_NEAR(body.x(), 2.0, 1e-12);
  EXPECT_NEAR(body.y(), 4.0, 1e-12);
  EXPECT_NEAR(std::cos(heading), -1.0, 1e-12);
  const auto legs = people.Legs(M_PI);
  ASSERT_EQ(legs.size(), 2u);
  for (const auto& leg : legs) EXPECT_DOUBLE_EQ(leg.radius_m, 0.06);
  // Across the walking direction the legs are 0.3 m apart, centred on the body.
  const Eigen::Vector2d left(0.0, -1.0);  // left of -x is -y
  EXPECT_NEAR((legs[0].center_m - legs[1].center_m).dot(left), 0.3, 1e-12);
  EXPECT_NEAR((0.5 * (legs[0].center_m + legs[1].center_m) - body).norm(), 0.0, 1e-12);
}

TEST(PeopleTest, LegsSwingWithGait) {
  PersonPath p;
  p.type = PersonPath::Type::kWalker;
  p.waypoints_m = {{0.0, 0.0}, {10.0, 0.0}};
  p.speed_mps = 1.0;
  const People people({p});
  // A quarter of a 0.7 m stride in: the front leg is a full 0.15 m swing ahead of the body.
  const double t = 0.7 / 4.0;
  const auto legs = people.Legs(t);
  EXPECT_NEAR(legs[0].center_m.x(), t + 0.15, 1e-12);
  EXPECT_NEAR(legs[1].center_m.x(), t - 0.15, 1e-12);
  // A whole stride later they are side by side again... at t = 0.7 both at the body's x.
  const auto together = people.Legs(0.7);
  EXPECT_NEAR(together[0].center_m.x(), 0.7, 1e-9);
  EXPECT_NEAR(together[1].center_m.x(), 0.7, 1e-9);
}

TEST(PeopleTest, WalkerGoesThereAndBack) {
  PersonPath p;
  p.type = PersonPath::Type::kWalker;
  p.waypoints_m = {{0.0, 0.0}, {4.0, 0.0}, {4.0, 2.0}};  // 6 m long
  p.speed_mps = 1.0;
  const People people({p});
  EXPECT_NEAR((people.BodyPosition(0, 5.0) - Eigen::Vector2d(4.0, 1.0)).norm(), 0.0, 1e-12);
  double heading = 0.0;
  // 8 m walked: 6 out and 2 back, at (4, 0) going back along -x... 2 m back from (4, 2) is (4, 0).
  EXPECT_NEAR((people.BodyPosition(0, 8.0, &heading) - Eigen::Vector2d(4.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((people.BodyPosition(0, 10.0, &heading) - Eigen::Vector2d(2.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::cos(heading), -1.0, 1e-12);
  EXPECT_NEAR((people.BodyPosition(0, 12.0) - Eigen::Vector2d(0.0, 0.0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace contextslam::eval
