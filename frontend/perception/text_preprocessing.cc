#include "frontend/perception/text_preprocessing.h"

#include <opencv2/imgproc.hpp>

namespace contextslam::frontend::perception {

std::vector<PreprocessedImage> PreprocessForText(const cv::Mat& image, const TextPreprocessingOptions& options) {
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  } else {
    grey = image;
  }
  if (options.upscale != 1.0) {
    cv::resize(grey, grey, cv::Size(), options.upscale, options.upscale, cv::INTER_CUBIC);
  }
  if (options.clahe_tile_px > 0) {
    const int tiles_x = std::max(1, grey.cols / options.clahe_tile_px);
    const int tiles_y = std::max(1, grey.rows / options.clahe_tile_px);
    cv::createCLAHE(options.clahe_clip_limit, cv::Size(tiles_x, tiles_y))->apply(grey, grey);
  }
  const int window = options.threshold_window_px | 1;  // odd, as the threshold needs
  std::vector<PreprocessedImage> out;
  // Ink darker than its surroundings becomes black on white.
  cv::Mat dark_text;
  cv::adaptiveThreshold(grey, dark_text, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY, window,
                        options.threshold_offset);
  out.push_back({dark_text, options.upscale});
  if (options.both_polarities) {
    cv::Mat inverted = 255 - grey, light_text;
    cv::adaptiveThreshold(inverted, light_text, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY, window,
                          options.threshold_offset);
    out.push_back({light_text, options.upscale});
  }
  return out;
}

}  // namespace contextslam::frontend::perception
