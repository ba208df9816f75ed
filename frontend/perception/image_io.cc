#include "frontend/perception/image_io.h"

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

namespace contextslam::frontend::perception {
namespace {

Result<cv::Mat> Read(const std::string& path, int flags) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return InputError{path, 0, "no such file"};
  cv::Mat image;
  try {
    image = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    return InputError{path, 0, "not a readable image: " + e.msg};
  }
  if (image.empty()) return InputError{path, 0, "not a readable image (corrupt, truncated or of an unknown format)"};
  return image;
}

}  // namespace

Result<cv::Mat> ReadColourImage(const std::string& path) { return Read(path, cv::IMREAD_COLOR); }

Result<cv::Mat> ReadDepthImage(const std::string& path) {
  auto image = Read(path, cv::IMREAD_UNCHANGED);
  if (!image) return image;
  if (image.value().type() != CV_16UC1) {
    return InputError{path, 0, "a depth image must be 16-bit single-channel, in millimetres"};
  }
  return image;
}

}  // namespace contextslam::frontend::perception
