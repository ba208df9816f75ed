#include "eval/vision_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "frontend/perception/context_identifier.h"

namespace contextslam::eval {
namespace {

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

std::string BoxText(const cv::Rect& box) {
  std::ostringstream out;
  out << "[" << box.x << "," << box.y << "," << box.width << "," << box.height << "]";
  return out.str();
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

frontend::Result<OcrBenchmarkResult> RunOcrBenchmark(const OcrBenchmarkOptions& options,
                                                     const frontend::perception::WordDictionary& dictionary) {
  auto reader = frontend::perception::TextReader::Create(options.reader);
  if (!reader) return reader.error();
  const frontend::perception::ContextIdentifier identifier(reader.value().get(), &dictionary);
  SignImageOptions signs = options.signs;
  if (signs.entries.empty()) signs.entries = dictionary.entries();
  OcrBenchmarkResult result;
  std::vector<double> seconds;
  for (int i = 0; i < options.images; ++i) {
    const std::uint64_t seed = options.first_seed + static_cast<std::uint64_t>(i);
    const SignImage sign = RenderSignImage(seed, signs);
    const auto start = std::chrono::steady_clock::now();
    const auto detections = identifier.Identify(sign.image);
    seconds.push_back(Seconds(start));
    ++result.images;
    result.truths += static_cast<int>(sign.texts.size());
    result.detections += static_cast<int>(detections.size());
    std::vector<bool> matched(sign.texts.size(), false);
    for (const auto& detection : detections) {
      const cv::Point centre(detection.box.x + detection.box.width / 2, detection.box.y + detection.box.height / 2);
      bool right = false;
      for (std::size_t t = 0; t < sign.texts.size() && !right; ++t) {
        if (!matched[t] && sign.texts[t].text == detection.text && sign.texts[t].box.contains(centre)) {
          matched[t] = right = true;
        }
      }
      if (right) {
        ++result.true_positives;
      } else {
        result.failures.push_back("seed " + std::to_string(seed) + ": false '" + detection.text + "' (read '" +
                                  detection.raw + "') at " + BoxText(detection.box));
      }
    }
    for (std::size_t t = 0; t < sign.texts.size(); ++t) {
      if (!matched[t]) {
        result.failures.push_back("seed " + std::to_string(seed) + ": missed '" + sign.texts[t].text + "' at " +
                                  BoxText(sign.texts[t].box) + " (" + sign.font + ", cap " +
                                  std::to_string(static_cast<int>(sign.cap_height_px)) + " px, yaw " +
                                  std::to_string(static_cast<int>(std::abs(sign.yaw_rad) * 180 / M_PI)) + "°" +
                                  (sign.light_on_dark ? ", light on dark" : "") + ")");
      }
    }
  }
  result.median_seconds = Median(seconds);
  return result;
}

TagBenchmarkResult RunTagBenchmark(const TagBenchmarkOptions& options) {
  const frontend::perception::TagDetector detector(options.detector);
  frontend::perception::CameraIntrinsics camera;
  camera.fx = options.tags.fx, camera.fy = options.tags.fy, camera.cx = options.tags.cx, camera.cy = options.tags.cy;
  camera.width = options.tags.width, camera.height = options.tags.height;
  TagBenchmarkResult result;
  std::vector<double> corner_errors, translation_errors, translation_fractions, rotation_errors, seconds;
  for (int i = 0; i < options.images; ++i) {
    const std::uint64_t seed = options.first_seed + static_cast<std::uint64_t>(i);
    const TagImage tag = RenderTagImage(seed, options.tags);
    const auto start = std::chrono::steady_clock::now();
    const auto detections = detector.Detect(tag.image, &camera, options.tags.tag_size_m);
    seconds.push_back(Seconds(start));
    ++result.images;
    bool found = false;
    for (const auto& detection : detections) {
      if (detection.id != tag.id) {
        ++result.wrong_ids;
        continue;
      }
      found = true;
      for (int k = 0; k < 4; ++k) corner_errors.push_back((detection.corners_px[k] - tag.corners_px[k]).norm());
      if (detection.pose) {
        const double error_m = (detection.pose->translation_m - tag.translation_m).norm();
        translation_errors.push_back(error_m);
        translation_fractions.push_back(error_m / tag.translation_m.norm());
        const Eigen::AngleAxisd difference(detection.pose->rotation.transpose() * tag.rotation);
        rotation_errors.push_back(std::abs(difference.angle()) * 180 / M_PI);
      }
    }
    if (found) {
      ++result.found;
    } else {
      result.failures.push_back("seed " + std::to_string(seed) + ": tag " + std::to_string(tag.id) + " missed (side " +
                                std::to_string(static_cast<int>(tag.side_px)) + " px, tilt " +
                                std::to_string(static_cast<int>(tag.tilt_rad * 180 / M_PI)) + "°)");
    }
  }
  result.median_corner_error_px = Median(corner_errors);
  result.max_corner_error_px =
      corner_errors.empty() ? 0.0 : *std::max_element(corner_errors.begin(), corner_errors.end());
  result.median_translation_error_m = Median(translation_errors);
  result.median_translation_error_fraction = Median(translation_fractions);
  result.median_rotation_error_deg = Median(rotation_errors);
  result.median_seconds = Median(seconds);
  return result;
}

}  // namespace contextslam::eval
