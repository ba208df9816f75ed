#include "eval/product_camera.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/eval/tiny_world.h"

namespace contextslam::eval {
namespace {

TEST(ProductCameraTest, SeesTagsInRangeBearingAndSightOnly) {
  // Robot at (4, 1) facing +x (max range 1.5 m, max bearing 0.6 rad). The inner wall's face is
  // at x = 5; a product on it at (4.98, 1.0) is 0.98 m ahead.
  const std::vector<Product> products = {
      {"tea", "TEA", 1, {4.98, 1.0}},              // on the wall face: seen
      {"far", "TEA", 2, {4.0 + 1.6, 5.0}},         // out of range (and elsewhere)
      {"side", "TEA", 3, {4.0 + 0.5, 1.0 + 0.5}},  // bearing pi/4 > 0.6: not seen
      {"behind", "TEA", 4, {5.4, 1.0}},            // behind the 0.2 m wall: not seen
      {"near", "TEA", 5, {4.6, 1.2}},              // bearing atan(0.2/0.6) = 0.32: seen
  };
  const ProductCamera camera(products, ProductCameraSettings());
  const auto seen = camera.VisibleProducts(testing::TinyWalls(), frontend::Pose2(4.0, 1.0, 0.0));
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].tag, 1);
  EXPECT_NEAR(seen[0].position_m.x(), 0.98, 1e-12);
  EXPECT_NEAR(seen[0].position_m.y(), 0.0, 1e-12);
  EXPECT_EQ(seen[1].tag, 5);
  EXPECT_NEAR(seen[1].position_m.x(), 0.6, 1e-12);
  EXPECT_NEAR(seen[1].position_m.y(), 0.2, 1e-12);
}

}  // namespace
}  // namespace contextslam::eval
