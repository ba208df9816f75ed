#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "frontend/perception/camera_model.h"

namespace contextslam::frontend::perception {

// A tag's pose in the camera's optical frame (z forward, x right, y down): a tag point p in the
// tag frame (centre origin, z out of the tag's back, as libapriltag defines it) is at
// rotation * p + translation_m.
struct TagPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  double object_space_error = 0.0;  // libapriltag's residual of the chosen pose
};

// One AprilTag found in an image (tag36h11; products carry one each, Section 3.6.3).
struct TagDetection {
  int id = 0;
  int hamming = 0;               // bits corrected
  double decision_margin = 0.0;  // how clearly the bits were read; low values are unreliable
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  // Corners in pixels (pixel centres at integer coordinates, as in the intrinsics), in
  // libapriltag's order: counter-clockwise around the tag as seen in the image (bottom-left,
  // bottom-right, top-right, top-left of the upright tag).
  std::array<Eigen::Vector2d, 4> corners_px;
  std::optional<TagPose> pose;  // with intrinsics and a tag size
};

struct TagDetectorOptions {
  // Resolution reduction of the quad search (1: full resolution; larger is faster and misses
  // small tags).
  float quad_decimate = 1.0f;
  float quad_sigma = 0.0f;  // Gaussian blur before the search
  bool refine_edges = true;
  int max_hamming = 1;  // detections with more corrected bits are dropped
  double min_decision_margin = 20.0;
  int threads = 1;
};

// Detects tag36h11 AprilTags with libapriltag. Not thread-safe: one per thread.
class TagDetector {
 public:
  explicit TagDetector(TagDetectorOptions options = {});
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  // The tags in 'image' (8-bit BGR or grey), in increasing id. With 'camera' and a positive
  // 'tag_size_m' (the black square's side), each carries its pose.
  std::vector<TagDetection> Detect(const cv::Mat& image, const CameraIntrinsics* camera = nullptr,
                                   double tag_size_m = 0.0) const;

 private:
  TagDetectorOptions options_;
  void* family_ = nullptr;    // apriltag_family_t
  void* detector_ = nullptr;  // apriltag_detector_t
};

}  // namespace contextslam::frontend::perception
