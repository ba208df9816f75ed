#include "eval/tag_camera.h"

#include <cmath>

#include <gtest/gtest.h>

namespace contextslam::eval {
namespace {

// A shelf whose face runs along y = 0, its wall below: 4 × 2 m of cells at 5 cm.
WallBitmap ShelfWalls() {
  WallBitmap walls;
  walls.width = 80;
  walls.height = 40;
  walls.origin_m = {0.0, -1.0};
  walls.occupied.assign(static_cast<std::size_t>(walls.width * walls.height), 0);
  for (int iy = 0; iy < 20; ++iy) {
    for (int ix = 0; ix < walls.width; ++ix) walls.occupied[static_cast<std::size_t>(iy * walls.width + ix)] = 1;
  }
  return walls;
}

// Two tags on the shelf face, seen from 0.45 m off it at a slant (the farther 36 px tall and
// foreshortened to a third of that across): the detector, as the search runs it, reads each id
// from the picture and puts it where it is, in the robot frame, to within 3 cm (its pose from
// small tags in a noised picture).
TEST(TagCameraTest, TheDetectorReadsEachTagBackAtItsPlaceInTheRobotFrame) {
  const WallBitmap walls = ShelfWalls();
  std::vector<Product> products(2);
  products[0].tag = 17, products[0].position_m = {1.1, 0.0};
  products[1].tag = 230, products[1].position_m = {1.6, 0.0};
  const frontend::Pose2 robot{0.3, 0.45, -0.35};
  std::vector<ProductSighting> visible;
  for (std::size_t i = 0; i < products.size(); ++i) {
    visible.push_back({i, products[i].tag, robot.Inverse().TransformPoint(products[i].position_m)});
  }
  const TagCameraOptions options;
  const cv::Mat image = RenderShelfTags(walls, products, visible, robot, options, 3);
  ASSERT_EQ(image.cols, 640);
  const frontend::perception::TagDetector detector(options.detector);
  const std::vector<search::TagSighting> read = ReadShelfTags(image, detector, options);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_NE(read[0].tag, read[1].tag);
  for (const search::TagSighting& tag : read) {
    const std::size_t i = tag.tag == 17 ? 0 : 1;
    EXPECT_EQ(tag.tag, products[i].tag);
    EXPECT_NEAR((tag.position_m - visible[i].position_m).norm(), 0.0, 0.03) << tag.tag;
  }
  // Nothing in view, nothing read: the picture alone makes the sightings.
  EXPECT_TRUE(ReadShelfTags(RenderShelfTags(walls, products, {}, robot, options, 3), detector, options).empty());
  // Seen from behind the shelf, or with an id tag36h11 does not have, a tag is not drawn.
  const frontend::Pose2 behind{1.3, -0.5, 1.57};
  std::vector<ProductSighting> from_behind = {{0, 17, behind.Inverse().TransformPoint(products[0].position_m)}};
  EXPECT_TRUE(
      ReadShelfTags(RenderShelfTags(walls, products, from_behind, behind, options, 3), detector, options).empty());
  std::vector<ProductSighting> unknown_id = visible;
  unknown_id[0].tag = 5000;
  unknown_id.resize(1);
  EXPECT_TRUE(
      ReadShelfTags(RenderShelfTags(walls, products, unknown_id, robot, options, 3), detector, options).empty());
}

}  // namespace
}  // namespace contextslam::eval
