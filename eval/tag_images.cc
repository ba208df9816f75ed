#include "eval/tag_images.h"

#include <cassert>
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <apriltag.h>
#include <tag36h11.h>

namespace contextslam::eval {
namespace {

constexpr int kSupersampling = 4;
constexpr int kCellPx = 32;  // texture pixels per cell

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

}  // namespace

cv::Mat TagCells(int id) {
  apriltag_family_t* family = tag36h11_create();
  assert(id >= 0 && static_cast<std::uint32_t>(id) < family->ncodes);
  image_u8_t* pattern = apriltag_to_image(family, id);
  cv::Mat cells = cv::Mat(pattern->height, pattern->width, CV_8UC1, pattern->buf, pattern->stride).clone();
  image_u8_destroy(pattern);
  tag36h11_destroy(family);
  return cells;
}

TagImage RenderTagImage(std::uint64_t seed, const TagImageOptions& options) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), 0x7a9u};
  std::mt19937_64 rng(sequence);
  TagImage out;
  out.id = std::uniform_int_distribution<int>(0, options.max_id)(rng);
  const cv::Mat cells = TagCells(out.id);
  const int total_cells = cells.cols;  // 10: white ring, black ring, 6 x 6 data bits
  const double black_cells = total_cells - 2;

  // 1. Pose: a tilt about a random in-plane axis, any in-plane rotation, a distance giving the
  // frontal side, a place that keeps the whole tag (with its white ring) in the image.
  out.tilt_rad = Uniform(rng, 0, options.max_tilt_rad);
  const double axis_angle = Uniform(rng, 0, 2 * M_PI), spin = Uniform(rng, -M_PI, M_PI);
  out.rotation = (Eigen::AngleAxisd(out.tilt_rad, Eigen::Vector3d(std::cos(axis_angle), std::sin(axis_angle), 0)) *
                  Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ()))
                     .toRotationMatrix();
  out.side_px = Uniform(rng, options.min_side_px, options.max_side_px);
  const double z = options.fx * options.tag_size_m / out.side_px;
  const double outer_m = options.tag_size_m * total_cells / black_cells;  // with the white ring
  const double reach_px = options.fx * outer_m * 0.75 / z + 2;            // half-diagonal plus margin
  const double u = Uniform(rng, reach_px, options.width - 1 - reach_px);
  const double v = Uniform(rng, reach_px, options.height - 1 - reach_px);
  out.translation_m = {(u - options.cx) / options.fx * z, (v - options.cy) / options.fy * z, z};
  auto project = [&](const Eigen::Vector3d& tag_point) {
    const Eigen::Vector3d p = out.rotation * tag_point + out.translation_m;
    return Eigen::Vector2d(options.fx * p.x() / p.z() + options.cx, options.fy * p.y() / p.z() + options.cy);
  };

  // 2. Ground-truth corners: the black square's, in libapriltag's order.
  const double h = options.tag_size_m / 2;
  const std::array<Eigen::Vector3d, 4> tag_corners{Eigen::Vector3d(-h, h, 0), Eigen::Vector3d(h, h, 0),
                                                   Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(-h, -h, 0)};
  for (int k = 0; k < 4; ++k) out.corners_px[k] = project(tag_corners[k]);

  // 3. The texture's outer corners (white ring included) → supersampled image. Texture and
  // image both put pixel centres at integers, so a pixel's outer edge is at -0.5.
  const int texture_px = total_cells * kCellPx;
  cv::Mat texture;
  cv::resize(cells, texture, cv::Size(texture_px, texture_px), 0, 0, cv::INTER_NEAREST);
  const double o = outer_m / 2;
  const std::array<Eigen::Vector3d, 4> outer{Eigen::Vector3d(-o, -o, 0), Eigen::Vector3d(o, -o, 0),
                                             Eigen::Vector3d(o, o, 0), Eigen::Vector3d(-o, o, 0)};
  const float edge = -0.5f, far_edge = texture_px - 0.5f;
  const std::array<cv::Point2f, 4> texture_points{cv::Point2f(edge, edge), cv::Point2f(far_edge, edge),
                                                  cv::Point2f(far_edge, far_edge), cv::Point2f(edge, far_edge)};
  std::array<cv::Point2f, 4> image_points;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d p = project(outer[k]);
    // Final pixel j spans supersampled pixels kS·j .. kS·j + kS - 1, centred at kS·j + (kS-1)/2.
    image_points[k] = cv::Point2f(static_cast<float>(kSupersampling * p.x() + (kSupersampling - 1) / 2.0),
                                  static_cast<float>(kSupersampling * p.y() + (kSupersampling - 1) / 2.0));
  }
  const cv::Mat homography = cv::getPerspectiveTransform(texture_points.data(), image_points.data());

  // 4. Render: a grey background with a gradient, the tag, averaged down, blurred, noised.
  const cv::Size big(options.width * kSupersampling, options.height * kSupersampling);
  const double background = Uniform(rng, 40, 200);
  cv::Mat canvas(big, CV_8UC1, cv::Scalar(background));
  cv::warpPerspective(texture, canvas, homography, big, cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  cv::Mat small;
  cv::resize(canvas, small, cv::Size(options.width, options.height), 0, 0, cv::INTER_AREA);
  cv::Mat image;
  small.convertTo(image, CV_32FC1, Uniform(rng, 0.6, 1.0), Uniform(rng, 0, 30));  // exposure
  const double sigma = Uniform(rng, 0, options.max_blur_sigma_px);
  if (sigma > 0.1) cv::GaussianBlur(image, image, cv::Size(), sigma);
  cv::Mat noise(image.size(), CV_32FC1);
  cv::RNG noise_rng(rng());
  noise_rng.fill(noise, cv::RNG::NORMAL, 0.0, Uniform(rng, 0, options.max_noise_sigma));
  image += noise;
  image.convertTo(out.image, CV_8UC1);
  return out;
}

}  // namespace contextslam::eval
