#include "eval/tag_camera.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "eval/tag_images.h"

namespace contextslam::eval {
namespace {

constexpr int kCellPx = 16;     // texture pixels per tag cell
constexpr int kTagCodes = 587;  // tag36h11's ids: 0 to 586

// The unit vector out of the shelf face at 'p': the mean of the directions in which the floor
// 0.1 m away is free, or towards 'fallback' where none or all are.
Eigen::Vector2d ShelfNormal(const WallBitmap& walls, const Eigen::Vector2d& p, const Eigen::Vector2d& fallback) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int free = 0;
  constexpr int kDirections = 16;
  for (int k = 0; k < kDirections; ++k) {
    const Eigen::Vector2d d(std::cos(2 * M_PI * k / kDirections), std::sin(2 * M_PI * k / kDirections));
    if (!walls.IsWall(p + 0.1 * d)) sum += d, ++free;
  }
  if (free == 0 || free == kDirections || sum.norm() < 1e-6) return fallback.normalized();
  return sum.normalized();
}

}  // namespace

cv::Mat RenderShelfTags(const WallBitmap& walls, const std::vector<Product>& products,
                        const std::vector<ProductSighting>& visible, const frontend::Pose2& robot_pose,
                        const TagCameraOptions& options, std::uint64_t seed) {
  const frontend::perception::CameraIntrinsics& k = options.camera.intrinsics;
  cv::Mat image(k.height, k.width, CV_8UC1, cv::Scalar(140));
  // World → optical frame: the robot's pose, then the camera's mounting.
  Eigen::Isometry3d world_from_robot = Eigen::Isometry3d::Identity();
  world_from_robot.linear() = Eigen::AngleAxisd(robot_pose.theta_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  world_from_robot.translation() = Eigen::Vector3d(robot_pose.x_m, robot_pose.y_m, 0.0);
  const Eigen::Isometry3d optical_from_world = (world_from_robot * options.camera.RobotFromOptical()).inverse();
  const double height = options.camera.mounting.position_m.z();
  std::vector<ProductSighting> far_first = visible;
  std::stable_sort(far_first.begin(), far_first.end(), [](const ProductSighting& a, const ProductSighting& b) {
    return a.position_m.squaredNorm() > b.position_m.squaredNorm();
  });
  for (const ProductSighting& sighting : far_first) {
    if (sighting.tag < 0 || sighting.tag >= kTagCodes) continue;
    const Eigen::Vector2d p = products[sighting.product_index].position_m;
    const Eigen::Vector2d normal = ShelfNormal(walls, p, robot_pose.Translation() - p);
    if (normal.dot(robot_pose.Translation() - p) <= 0.0) continue;  // its back to the camera
    // The tag frame (libapriltag's: x right, y down, z into the tag) in the world.
    const Eigen::Vector3d z(-normal.x(), -normal.y(), 0.0), y(0.0, 0.0, -1.0);
    const Eigen::Vector3d x = y.cross(z);
    const Eigen::Vector3d centre(p.x(), p.y(), height);
    const cv::Mat cells = TagCells(sighting.tag);
    const double outer = 0.5 * options.tag_size_m * cells.cols / (cells.cols - 2);  // with the white ring
    const std::array<Eigen::Vector2d, 4> corners{Eigen::Vector2d(-outer, -outer), Eigen::Vector2d(outer, -outer),
                                                 Eigen::Vector2d(outer, outer), Eigen::Vector2d(-outer, outer)};
    std::array<cv::Point2f, 4> image_points;
    bool in_front = true;
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d q = optical_from_world * (centre + corners[c].x() * x + corners[c].y() * y);
      in_front = in_front && q.z() > 0.05;
      image_points[c] =
          cv::Point2f(static_cast<float>(k.fx * q.x() / q.z() + k.cx), static_cast<float>(k.fy * q.y() / q.z() + k.cy));
    }
    if (!in_front) continue;
    cv::Mat texture;
    const int texture_px = cells.cols * kCellPx;
    cv::resize(cells, texture, cv::Size(texture_px, texture_px), 0, 0, cv::INTER_NEAREST);
    const float edge = -0.5f, far_edge = texture_px - 0.5f;
    const std::array<cv::Point2f, 4> texture_points{cv::Point2f(edge, edge), cv::Point2f(far_edge, edge),
                                                    cv::Point2f(far_edge, far_edge), cv::Point2f(edge, far_edge)};
    const cv::Mat homography = cv::getPerspectiveTransform(texture_points.data(), image_points.data());
    cv::warpPerspective(texture, image, homography, image.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  }
  if (options.noise_sigma > 0.0) {
    cv::Mat noise(image.size(), CV_16SC1);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, options.noise_sigma);
    cv::Mat noisy;
    image.convertTo(noisy, CV_16SC1);
    noisy += noise;
    noisy.convertTo(image, CV_8UC1);
  }
  return image;
}

std::vector<search::TagSighting> ReadShelfTags(const cv::Mat& image, const frontend::perception::TagDetector& detector,
                                               const TagCameraOptions& options) {
  std::vector<search::TagSighting> tags;
  const Eigen::Isometry3d robot_from_optical = options.camera.RobotFromOptical();
  for (const frontend::perception::TagDetection& d :
       detector.Detect(image, &options.camera.intrinsics, options.tag_size_m)) {
    if (!d.pose) continue;
    const Eigen::Vector3d in_robot = robot_from_optical * d.pose->translation_m;
    tags.push_back({d.id, in_robot.head<2>()});
  }
  return tags;
}

}  // namespace contextslam::eval
