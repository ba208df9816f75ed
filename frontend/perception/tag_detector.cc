#include "frontend/perception/tag_detector.h"

#include <algorithm>
#include <cstdlib>

#include <opencv2/imgproc.hpp>

#include <apriltag.h>
#include <apriltag_pose.h>
#include <tag36h11.h>

namespace contextslam::frontend::perception {
namespace {

apriltag_detector_t* Detector(void* p) { return static_cast<apriltag_detector_t*>(p); }

// libapriltag puts pixel centres at half-integer coordinates (pixel i spans [i, i+1)); OpenCV
// and camera intrinsics put them at integers. Measured: generated tags whose true corners are
// known come out 0.5 px right of and below them in both axes (docs/perception.md).
constexpr double kAprilTagPixelOffset = 0.5;

}  // namespace

TagDetector::TagDetector(TagDetectorOptions options) : options_(options) {
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(detector, family, options_.max_hamming);
  detector->quad_decimate = options_.quad_decimate;
  detector->quad_sigma = options_.quad_sigma;
  detector->refine_edges = options_.refine_edges;
  detector->nthreads = options_.threads;
  family_ = family;
  detector_ = detector;
}

TagDetector::~TagDetector() {
  apriltag_detector_destroy(Detector(detector_));
  tag36h11_destroy(static_cast<apriltag_family_t*>(family_));
}

std::vector<TagDetection> TagDetector::Detect(const cv::Mat& image, const CameraIntrinsics* camera,
                                              double tag_size_m) const {
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image.isContinuous() ? image : image.clone();
  }
  image_u8_t frame{grey.cols, grey.rows, static_cast<int32_t>(grey.step), grey.data};
  zarray_t* found = apriltag_detector_detect(Detector(detector_), &frame);
  std::vector<TagDetection> detections;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(found, i, &d);
    if (d->hamming > options_.max_hamming || d->decision_margin < options_.min_decision_margin) continue;
    TagDetection detection;
    detection.id = d->id;
    detection.hamming = d->hamming;
    detection.decision_margin = d->decision_margin;
    detection.centre_px = {d->c[0] - kAprilTagPixelOffset, d->c[1] - kAprilTagPixelOffset};
    for (int k = 0; k < 4; ++k) {
      detection.corners_px[k] = {d->p[k][0] - kAprilTagPixelOffset, d->p[k][1] - kAprilTagPixelOffset};
    }
    if (camera != nullptr && tag_size_m > 0) {
      // The principal point in libapriltag's pixel coordinates.
      apriltag_detection_info_t info{
          d, tag_size_m, camera->fx, camera->fy, camera->cx + kAprilTagPixelOffset, camera->cy + kAprilTagPixelOffset};
      apriltag_pose_t pose{nullptr, nullptr};
      TagPose result;
      result.object_space_error = estimate_tag_pose(&info, &pose);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) result.rotation(r, c) = MATD_EL(pose.R, r, c);
        result.translation_m[r] = MATD_EL(pose.t, r, 0);
      }
      // Debian's libapriltag does not export matd_destroy; a matd_t is one calloc'd block
      // (header and data), which is all matd_destroy frees.
      std::free(pose.R);
      std::free(pose.t);
      detection.pose = result;
    }
    detections.push_back(detection);
  }
  apriltag_detections_destroy(found);
  std::sort(detections.begin(), detections.end(),
            [](const TagDetection& a, const TagDetection& b) { return a.id < b.id; });
  return detections;
}

}  // namespace contextslam::frontend::perception
