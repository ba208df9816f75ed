#include "eval/product_camera.h"

#include "eval/visibility.h"

namespace contextslam::eval {

std::vector<ProductSighting> ProductCamera::VisibleProducts(const WallBitmap& walls,
                                                            const frontend::Pose2& robot_pose) const {
  std::vector<ProductSighting> seen;
  for (std::size_t i = 0; i < products_.size(); ++i) {
    const Eigen::Vector2d p = products_[i].position_m;
    if (InFieldOfView(robot_pose, p, settings_.max_range_m, settings_.max_bearing_rad) &&
        HasLineOfSight(walls, robot_pose.Translation(), p)) {
      seen.push_back({i, products_[i].tag, robot_pose.Inverse().TransformPoint(p)});
    }
  }
  return seen;
}

}  // namespace contextslam::eval
