#include "frontend/perception/text_preprocessing.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace contextslam::frontend::perception {
namespace {

// 'binary' (ink black on white) without the ink components that cannot be characters.
cv::Mat KeepCharacterComponents(const cv::Mat& binary, const TextPreprocessingOptions& options) {
  cv::Mat labels, stats, centroids;
  const cv::Mat ink = binary == 0;
  const int count = cv::connectedComponentsWithStats(ink, labels, stats, centroids, 8, CV_32S);
  const double max_height = options.max_component_height * binary.rows;
  const double min_area = options.min_component_px * options.upscale * options.upscale;
  std::vector<std::uint8_t> drop(static_cast<std::size_t>(count), 0);
  for (int i = 1; i < count; ++i) {
    const double area = stats.at<int>(i, cv::CC_STAT_AREA);
    const double height = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    const double width = stats.at<int>(i, cv::CC_STAT_WIDTH);
    const double fill = area / (height * width);
    drop[static_cast<std::size_t>(i)] = area < min_area || height > max_height || fill < options.min_component_fill ||
                                        width > options.max_component_elongation * height;
  }
  cv::Mat out = binary.clone();
  for (int row = 0; row < out.rows; ++row) {
    const int* label = labels.ptr<int>(row);
    std::uint8_t* pixel = out.ptr<std::uint8_t>(row);
    for (int column = 0; column < out.cols; ++column) {
      if (drop[static_cast<std::size_t>(label[column])]) pixel[column] = 255;
    }
  }
  return out;
}

}  // namespace

std::vector<PreprocessedImage> PreprocessForText(const cv::Mat& image, const TextPreprocessingOptions& options) {
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  } else {
    grey = image;
  }
  if (options.median_px > 1) cv::medianBlur(grey, grey, options.median_px | 1);
  if (options.upscale != 1.0) {
    cv::resize(grey, grey, cv::Size(), options.upscale, options.upscale, cv::INTER_CUBIC);
  }
  if (options.clahe_tile_px > 0) {
    const double tile = options.clahe_tile_px * options.upscale;
    const int tiles_x = std::max(1, static_cast<int>(grey.cols / tile));
    const int tiles_y = std::max(1, static_cast<int>(grey.rows / tile));
    cv::createCLAHE(options.clahe_clip_limit, cv::Size(tiles_x, tiles_y))->apply(grey, grey);
  }
  // Odd, as the threshold needs, and at least 3.
  const int window = std::max(3, static_cast<int>(std::lround(options.threshold_window_px * options.upscale)) | 1);
  std::vector<PreprocessedImage> out;
  // Ink darker than its surroundings becomes black on white.
  cv::Mat dark_text;
  cv::adaptiveThreshold(grey, dark_text, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY, window,
                        options.threshold_offset);
  out.push_back({KeepCharacterComponents(dark_text, options), options.upscale});
  if (options.both_polarities) {
    cv::Mat inverted = 255 - grey, light_text;
    cv::adaptiveThreshold(inverted, light_text, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY, window,
                          options.threshold_offset);
    out.push_back({KeepCharacterComponents(light_text, options), options.upscale});
  }
  return out;
}

}  // namespace contextslam::frontend::perception
