#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace contextslam::eval {

// How generated aisle-sign images vary (the OCR benchmark and tests of Section 3.2's reader).
struct SignImageOptions {
  int width = 640, height = 480;
  // The entries a sign lists, one per line; a sign draws min_lines..max_lines distinct ones.
  std::vector<std::string> entries;
  int min_lines = 1, max_lines = 4;
  // TrueType fonts to draw in; empty: DebianSignFonts().
  std::vector<std::string> fonts;
  // Height of a capital letter in the final image, pixels (before the perspective warp).
  double min_cap_height_px = 16.0, max_cap_height_px = 40.0;
  // Rotation of the sign about its vertical axis away from facing the camera (up to), and
  // about its horizontal axis and in its own plane (up to), radians.
  double max_yaw_rad = 0.698;  // 40°
  double max_pitch_rad = 0.26;
  double max_roll_rad = 0.09;
  double max_blur_sigma_px = 1.2;  // Gaussian blur, sigma drawn uniformly up to this
  double max_noise_sigma = 8.0;    // additive Gaussian noise, grey levels
  // Uneven lighting: brightness falls by up to this fraction across the image.
  double max_lighting_falloff = 0.5;
  double light_on_dark_probability = 0.5;
  // Strings that are not entries (random capitals, prices) drawn in the background, so that
  // the dictionary filter has something to reject.
  int max_distractors = 3;
};

// One entry drawn on a sign, and where its ink lies in the image.
struct SignText {
  std::string text;
  cv::Rect box;                        // bounding box of the warped ink, pixels
  std::array<cv::Point2f, 4> corners;  // the ink box's corners, warped (TL, TR, BR, BL)
};

struct SignImage {
  cv::Mat image;  // 8-bit BGR
  std::vector<SignText> texts;
  std::string font;
  bool light_on_dark = false;
  double yaw_rad = 0.0;
  double cap_height_px = 0.0;
};

// The TrueType fonts of Debian's fonts-dejavu-core, fonts-liberation and fonts-freefont-ttf
// that are installed (regular and bold sans and serif faces).
std::vector<std::string> DebianSignFonts();

// Renders sign image number 'seed' (same seed and options, same image): a flat sign with
// entries in one font, warped in perspective onto a cluttered background, then lit unevenly,
// blurred and noised. Requires options.entries and at least one font.
SignImage RenderSignImage(std::uint64_t seed, const SignImageOptions& options);

}  // namespace contextslam::eval
