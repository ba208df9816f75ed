#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace contextslam::frontend::perception {

struct TextPreprocessingOptions {
  // A median filter of this side (pixels, odd; 0: off) first removes sensor noise, which the
  // local threshold would turn into specks that slow Tesseract down by orders of magnitude.
  int median_px = 3;
  // Images are scaled up by this factor before binarisation: Tesseract reads text best when
  // capitals are 20-40 px high, and a 640 x 480 frame's signs are often smaller (capitals of
  // 16 px, and the far end of a sign seen at 40 degrees). The sizes below are in the original
  // image's pixels, so that they mean the same at any factor.
  double upscale = 2.5;
  // Contrast normalisation by CLAHE over tiles of this many pixels (0: off); it evens out the
  // lighting across a sign before the threshold.
  double clahe_tile_px = 32.0;
  double clahe_clip_limit = 2.0;
  // Adaptive (local mean) threshold: window side in pixels, and the offset below the local mean
  // (grey levels) that counts as ink.
  double threshold_window_px = 25.0;
  double threshold_offset = 20.0;
  // Ink components that cannot be characters are removed: smaller than this many square pixels
  // (specks), taller than this fraction of the image, filling less than this fraction of their
  // bounding box (the outline of a sign or a shelf, which makes Tesseract's layout analysis
  // take the text inside for a picture), or longer than this many times their height (edges of
  // shelves, which Tesseract joins to the word above).
  double min_component_px = 6.0;
  double max_component_height = 0.25;
  double min_component_fill = 0.12;
  double max_component_elongation = 10.0;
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
