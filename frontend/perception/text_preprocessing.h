#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace contextslam::frontend::perception {

struct TextPreprocessingOptions {
  // Images are scaled up by this factor before binarisation: Tesseract reads text best when
  // capitals are 20-40 px high, and a 640 x 480 frame's signs are often smaller.
  double upscale = 2.0;
  // Contrast normalisation by CLAHE over tiles of this many pixels (0: off); it evens out the
  // lighting across a sign before the threshold.
  int clahe_tile_px = 64;
  double clahe_clip_limit = 2.0;
  // Adaptive (local mean) threshold: window side in pixels of the upscaled image, and the
  // offset below the local mean that counts as ink.
  int threshold_window_px = 51;
  double threshold_offset = 10.0;
  // Also read the inverted image, for light text on a dark sign.
  bool both_polarities = true;
};

// One binary image for the OCR engine (dark text on white) and the scale that maps its pixels
// back to the original image's (original = binary / scale).
struct PreprocessedImage {
  cv::Mat binary;
  double scale = 1.0;
};

// Grey, contrast normalisation, upscaling and local binarisation of a BGR or grey image; one
// result per polarity (dark-on-light first, then light-on-dark when both_polarities).
std::vector<PreprocessedImage> PreprocessForText(const cv::Mat& image, const TextPreprocessingOptions& options);

}  // namespace contextslam::frontend::perception
