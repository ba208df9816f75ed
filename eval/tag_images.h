#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace contextslam::eval {

// How generated AprilTag images vary (the tag benchmark and tests).
struct TagImageOptions {
  int width = 640, height = 480;
  // The pinhole camera that takes the picture (pixel centres at integer coordinates).
  double fx = 500.0, fy = 500.0, cx = 319.5, cy = 239.5;
  double tag_size_m = 0.10;  // side of the black square
  // Side of the black square in pixels were it facing the camera (foreshortening by the tilt
  // makes the projected sides shorter).
  double min_side_px = 30.0, max_side_px = 120.0;
  double max_tilt_rad = 0.698;  // 40°, about a random axis in the tag's plane
  double max_blur_sigma_px = 0.8;
  double max_noise_sigma = 4.0;  // grey levels
  int max_id = 586;              // ids drawn from 0..max_id (tag36h11 has 587)
};

// A tag36h11 image with its ground truth. Corners are in libapriltag's order (counter-clockwise
// in the image starting at the upright tag's bottom-left), in pixels with pixel centres at
// integer coordinates; the pose maps tag-frame points (centre origin, x right, y down, z into
// the tag) to the camera's optical frame.
struct TagImage {
  cv::Mat image;  // 8-bit grey
  int id = 0;
  std::array<Eigen::Vector2d, 4> corners_px;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  double tilt_rad = 0.0;
  double side_px = 0.0;  // frontal side, pixels
};

// The family's bit pattern of tag 'id' as libapriltag lays it out (tag36h11: 10 x 10 cells,
// the outer ring white, the next black, 6 x 6 data bits inside), one byte per cell, 0 or 255.
cv::Mat TagCells(int id);

// Renders tag image number 'seed' (same seed and options, same image): one tag drawn from its
// cells in 3D with a random tilt, in-plane rotation, distance and place, rendered 4x
// supersampled and averaged down, on a grey background, then blurred and noised.
TagImage RenderTagImage(std::uint64_t seed, const TagImageOptions& options);

}  // namespace contextslam::eval
