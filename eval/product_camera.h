#pragma once

#include <vector>

#include <Eigen/Core>

#include "eval/wall_bitmap.h"
#include "eval/world.h"
#include "frontend/pose2.h"

namespace contextslam::eval {

// A product tag seen by the product camera: the product and its tag's position in the robot
// frame (x forward, y left), metres.
struct ProductSighting {
  std::size_t product_index = 0;
  int tag = 0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
};

// The simulated product (AprilTag) camera for the search stack: a product's tag is seen, without
// noise, when it is within max_range and max_bearing of the heading and in line of sight.
class ProductCamera {
 public:
  ProductCamera(std::vector<Product> products, const ProductCameraSettings& settings)
      : products_(std::move(products)), settings_(settings) {}

  // The tags visible from the robot at 'robot_pose' (world frame), in product order.
  std::vector<ProductSighting> VisibleProducts(const WallBitmap& walls, const frontend::Pose2& robot_pose) const;

  const std::vector<Product>& products() const { return products_; }

 private:
  std::vector<Product> products_;
  ProductCameraSettings settings_;
};

}  // namespace contextslam::eval
