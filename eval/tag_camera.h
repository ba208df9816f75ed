#pragma once

// The product camera as pictures, for a search that reads its products from images: each tag
// the ProductCamera sees (range, bearing, line of sight) is drawn as the tag36h11 of its id on
// its shelf face, level with the camera, into the picture of a pinhole camera on the robot, and
// ReadShelfTags finds them again with the AprilTag detector (frontend/perception). The robot
// then knows of a product only what the detector made of the picture.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "eval/product_camera.h"
#include "eval/wall_bitmap.h"
#include "eval/world.h"
#include "frontend/perception/camera_model.h"
#include "frontend/perception/tag_detector.h"
#include "frontend/pose2.h"
#include "search/search_robot.h"

namespace contextslam::eval {

struct TagCameraOptions {
  // 640 × 480, f = 500 px (±0.57 rad across, about the product camera's ±0.6), 0.5 m above the
  // floor, looking ahead; tags hang at its height.
  frontend::perception::CameraModel camera = [] {
    frontend::perception::CameraModel c;
    c.intrinsics = {500.0, 500.0, 319.5, 239.5, 640, 480};
    c.mounting.position_m = {0.0, 0.0, 0.5};
    return c;
  }();
  double tag_size_m = 0.10;  // the black square's side
  double noise_sigma = 2.0;  // grey levels
  // Tags are small at the camera's 1.5 m: the quad search at half resolution still finds them.
  frontend::perception::TagDetectorOptions detector = [] {
    frontend::perception::TagDetectorOptions d;
    d.quad_decimate = 2.0f;
    return d;
  }();
};

// The picture the camera takes from 'robot_pose' (world frame) of the tags in 'visible' (of
// 'products'), each facing out of its shelf: the direction from the tag to the free cells
// around it in 'walls'; the farther drawn first, a tag seen from behind not at all, nor one
// whose id tag36h11 does not have (0–586). Grey background, Gaussian noise drawn from 'seed'.
cv::Mat RenderShelfTags(const WallBitmap& walls, const std::vector<Product>& products,
                        const std::vector<ProductSighting>& visible, const frontend::Pose2& robot_pose,
                        const TagCameraOptions& options, std::uint64_t seed);

// The tags 'detector' finds in 'image', each at its detected centre in the robot frame (x
// forward, y left).
std::vector<search::TagSighting> ReadShelfTags(const cv::Mat& image, const frontend::perception::TagDetector& detector,
                                               const TagCameraOptions& options);

}  // namespace contextslam::eval
