#include "eval/sign_images.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <filesystem>
#include <random>

#include <opencv2/freetype.hpp>
#include <opencv2/imgproc.hpp>

namespace contextslam::eval {
namespace {

constexpr const char* kFontPaths[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf",
    "/usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf",
    "/usr/share/fonts/truetype/dejavu/DejaVuSansCondensed-Bold.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Bold.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSerif-Bold.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSansNarrow-Bold.ttf",
    "/usr/share/fonts/truetype/freefont/FreeSans.ttf",
    "/usr/share/fonts/truetype/freefont/FreeSansBold.ttf",
    "/usr/share/fonts/truetype/freefont/FreeSerifBold.ttf",
};

// Font size (em height) on the flat sign; the warp scales it to the drawn cap height.
constexpr int kCanvasFontPx = 64;

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
int UniformInt(std::mt19937_64& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

// The bounding box of the non-zero pixels of 'mask', or an empty rectangle.
cv::Rect InkBox(const cv::Mat& mask) {
  std::vector<cv::Point> points;
  cv::findNonZero(mask, points);
  return points.empty() ? cv::Rect() : cv::boundingRect(points);
}

std::string RandomDistractor(std::mt19937_64& rng) {
  if (UniformInt(rng, 0, 1) == 0) {
    return std::to_string(UniformInt(rng, 1, 19)) + "." + std::to_string(UniformInt(rng, 10, 99));
  }
  std::string word;
  const int length = UniformInt(rng, 4, 7);
  for (int i = 0; i < length; ++i) word += static_cast<char>('A' + UniformInt(rng, 0, 25));
  return word;
}

// A background of shelf-like bands and boxes in muted colours.
cv::Mat Background(std::mt19937_64& rng, int width, int height) {
  cv::Mat image(height, width, CV_8UC3);
  const cv::Scalar base(Uniform(rng, 60, 200), Uniform(rng, 60, 200), Uniform(rng, 60, 200));
  image.setTo(base);
  const int shapes = UniformInt(rng, 4, 10);
  for (int i = 0; i < shapes; ++i) {
    const cv::Point a(UniformInt(rng, 0, width), UniformInt(rng, 0, height));
    const cv::Point b(a.x + UniformInt(rng, 20, width / 2), a.y + UniformInt(rng, 10, height / 3));
    cv::rectangle(image, a, b, cv::Scalar(Uniform(rng, 30, 230), Uniform(rng, 30, 230), Uniform(rng, 30, 230)),
                  cv::FILLED);
  }
  return image;
}

}  // namespace

std::vector<std::string> DebianSignFonts() {
  std::vector<std::string> fonts;
  for (const char* path : kFontPaths) {
    if (std::filesystem::exists(path)) fonts.emplace_back(path);
  }
  return fonts;
}

SignImage RenderSignImage(std::uint64_t seed, const SignImageOptions& options) {
  assert(!options.entries.empty());
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), 0x5167u};
  std::mt19937_64 rng(sequence);
  const std::vector<std::string> fonts = options.fonts.empty() ? DebianSignFonts() : options.fonts;
  assert(!fonts.empty());

  SignImage out;
  out.font = fonts[static_cast<std::size_t>(UniformInt(rng, 0, static_cast<int>(fonts.size()) - 1))];
  out.light_on_dark = Uniform(rng, 0, 1) < options.light_on_dark_probability;
  cv::Ptr<cv::freetype::FreeType2> font = cv::freetype::createFreeType2();
  font->loadFontData(out.font, 0);

  // 1. The entries, distinct, in a random order.
  std::vector<std::string> entries = options.entries;
  std::shuffle(entries.begin(), entries.end(), rng);
  const int max_lines = std::min<int>(options.max_lines, static_cast<int>(entries.size()));
  entries.resize(static_cast<std::size_t>(UniformInt(rng, std::min(options.min_lines, max_lines), max_lines)));

  // 2. The flat sign: lines centred, each line's ink box measured on its own mask.
  const int line_pitch = kCanvasFontPx * 3 / 2;
  int text_width = 0;
  for (const std::string& entry : entries) {
    int baseline = 0;
    text_width = std::max(text_width, font->getTextSize(entry, kCanvasFontPx, -1, &baseline).width);
  }
  const int margin = kCanvasFontPx;
  const cv::Size canvas_size(text_width + 2 * margin, static_cast<int>(entries.size()) * line_pitch + margin);
  cv::Mat ink(canvas_size, CV_8UC1, cv::Scalar(0));
  std::vector<cv::Rect> ink_boxes;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    int baseline = 0;
    const cv::Size size = font->getTextSize(entries[i], kCanvasFontPx, -1, &baseline);
    const cv::Point origin((canvas_size.width - size.width) / 2,
                           margin / 2 + static_cast<int>(i + 1) * line_pitch - line_pitch / 4);
    cv::Mat line_colour(canvas_size, CV_8UC3, cv::Scalar::all(0)), line_mask;  // freetype draws on BGR only
    font->putText(line_colour, entries[i], origin, kCanvasFontPx, cv::Scalar::all(255), -1, cv::LINE_AA, true);
    cv::cvtColor(line_colour, line_mask, cv::COLOR_BGR2GRAY);
    ink_boxes.push_back(InkBox(line_mask));
    ink |= line_mask;
  }
  // A capital's height on the canvas, to scale the sign to the drawn size.
  int baseline = 0;
  const double canvas_cap_px = font->getTextSize("H", kCanvasFontPx, -1, &baseline).height;

  // 3. The sign's corners in the image: rotated in 3D, projected by a pinhole camera.
  out.cap_height_px = Uniform(rng, options.min_cap_height_px, options.max_cap_height_px);
  const double scale = out.cap_height_px / canvas_cap_px;  // image px per canvas px, frontal
  out.yaw_rad = Uniform(rng, -options.max_yaw_rad, options.max_yaw_rad);
  const double pitch = Uniform(rng, -options.max_pitch_rad, options.max_pitch_rad);
  const double roll = Uniform(rng, -options.max_roll_rad, options.max_roll_rad);
  const cv::Matx33d rotation =
      cv::Matx33d(std::cos(out.yaw_rad), 0, std::sin(out.yaw_rad), 0, 1, 0, -std::sin(out.yaw_rad), 0,
                  std::cos(out.yaw_rad)) *
      cv::Matx33d(1, 0, 0, 0, std::cos(pitch), -std::sin(pitch), 0, std::sin(pitch), std::cos(pitch)) *
      cv::Matx33d(std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll), 0, 0, 0, 1);
  const double focal_px = 600.0, distance = focal_px;  // the sign's centre at unit magnification
  auto project = [&](double x, double y) {             // canvas pixel → image pixel, about the image centre
    const cv::Vec3d p =
        rotation * cv::Vec3d((x - canvas_size.width / 2.0) * scale, (y - canvas_size.height / 2.0) * scale, 0.0);
    return cv::Point2f(static_cast<float>(focal_px * p[0] / (distance + p[2])),
                       static_cast<float>(focal_px * p[1] / (distance + p[2])));
  };
  const std::array<cv::Point2f, 4> canvas_corners{cv::Point2f(0, 0), cv::Point2f(canvas_size.width, 0),
                                                  cv::Point2f(canvas_size.width, canvas_size.height),
                                                  cv::Point2f(0, canvas_size.height)};
  std::array<cv::Point2f, 4> image_corners;
  for (int k = 0; k < 4; ++k) image_corners[k] = project(canvas_corners[k].x, canvas_corners[k].y);
  // Shift the sign to a random place where it fits (centred when it does not).
  float min_x = image_corners[0].x, max_x = min_x, min_y = image_corners[0].y, max_y = min_y;
  for (const cv::Point2f& corner : image_corners) {
    min_x = std::min(min_x, corner.x), max_x = std::max(max_x, corner.x);
    min_y = std::min(min_y, corner.y), max_y = std::max(max_y, corner.y);
  }
  const cv::Rect2f extent(min_x, min_y, max_x - min_x, max_y - min_y);
  const double free_x = options.width - extent.width, free_y = options.height - extent.height;
  const cv::Point2f shift(static_cast<float>((free_x > 0 ? Uniform(rng, 0, free_x) : free_x / 2) - extent.x),
                          static_cast<float>((free_y > 0 ? Uniform(rng, 0, free_y) : free_y / 2) - extent.y));
  for (cv::Point2f& corner : image_corners) corner += shift;
  const cv::Mat homography = cv::getPerspectiveTransform(canvas_corners.data(), image_corners.data());

  // 4. Background with distractors, then the sign panel and its text.
  out.image = Background(rng, options.width, options.height);
  const int distractors = UniformInt(rng, 0, options.max_distractors);
  for (int i = 0; i < distractors; ++i) {
    const cv::Point at(UniformInt(rng, 0, options.width - 80), UniformInt(rng, 20, options.height - 5));
    const int value = UniformInt(rng, 0, 1) ? 20 : 235;
    font->putText(out.image, RandomDistractor(rng), at, UniformInt(rng, 18, 36), cv::Scalar::all(value), -1,
                  cv::LINE_AA, true);
  }
  const double light = Uniform(rng, 200, 250), dark = Uniform(rng, 10, 70);
  const cv::Scalar panel = cv::Scalar::all(out.light_on_dark ? dark : light);
  const cv::Scalar text = cv::Scalar::all(out.light_on_dark ? light : dark);
  // The anti-aliased ink blends text into the panel colour.
  cv::Mat alpha, alpha3, sign;
  ink.convertTo(alpha, CV_32FC1, 1.0 / 255);
  cv::cvtColor(alpha, alpha3, cv::COLOR_GRAY2BGR);
  cv::Mat panel_f(canvas_size, CV_32FC3, panel), text_f(canvas_size, CV_32FC3, text);
  cv::Mat blended_sign = text_f.mul(alpha3) + panel_f.mul(cv::Scalar::all(1.0) - alpha3);
  blended_sign.convertTo(sign, CV_8UC3);
  // Tint the sign a little, as printed signs are rarely pure grey.
  cv::add(sign, cv::Scalar(Uniform(rng, -15, 15), Uniform(rng, -15, 15), Uniform(rng, -15, 15)), sign);
  cv::Mat warped, coverage;
  cv::warpPerspective(sign, warped, homography, out.image.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::warpPerspective(cv::Mat(canvas_size, CV_8UC1, cv::Scalar(255)), coverage, homography, out.image.size(),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::Mat coverage3, blended;
  cv::cvtColor(coverage, coverage3, cv::COLOR_GRAY2BGR);
  coverage3.convertTo(coverage3, CV_32FC3, 1.0 / 255);
  cv::Mat background_f, warped_f;
  out.image.convertTo(background_f, CV_32FC3);
  warped.convertTo(warped_f, CV_32FC3);
  blended = warped_f.mul(coverage3) + background_f.mul(cv::Scalar::all(1.0) - coverage3);

  // 5. Uneven lighting: a linear falloff in a random direction.
  const double falloff = Uniform(rng, 0, options.max_lighting_falloff);
  const double angle = Uniform(rng, 0, 2 * M_PI);
  cv::Mat lighting(options.height, options.width, CV_32FC1);
  for (int row = 0; row < options.height; ++row) {
    auto* values = lighting.ptr<float>(row);
    for (int column = 0; column < options.width; ++column) {
      const double along =
          ((column - options.width / 2.0) * std::cos(angle) + (row - options.height / 2.0) * std::sin(angle)) /
          std::hypot(options.width, options.height);
      values[column] = static_cast<float>(1.0 - falloff * (0.5 + along));
    }
  }
  cv::Mat lighting3;
  cv::cvtColor(lighting, lighting3, cv::COLOR_GRAY2BGR);
  blended = blended.mul(lighting3);

  // 6. Blur and sensor noise.
  const double sigma = Uniform(rng, 0, options.max_blur_sigma_px);
  if (sigma > 0.1) cv::GaussianBlur(blended, blended, cv::Size(), sigma);
  cv::Mat noise(blended.size(), CV_32FC3);
  cv::RNG noise_rng(rng());  // OpenCV's own generator, seeded from ours
  noise_rng.fill(noise, cv::RNG::NORMAL, 0.0, Uniform(rng, 0, options.max_noise_sigma));
  blended += noise;
  blended.convertTo(out.image, CV_8UC3);

  // 7. Ground truth: each line's ink box, warped.
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const cv::Rect& box = ink_boxes[i];
    std::vector<cv::Point2f> corners{cv::Point2f(box.x, box.y), cv::Point2f(box.x + box.width, box.y),
                                     cv::Point2f(box.x + box.width, box.y + box.height),
                                     cv::Point2f(box.x, box.y + box.height)};
    std::vector<cv::Point2f> warped_corners;
    cv::perspectiveTransform(corners, warped_corners, homography);
    SignText truth;
    truth.text = entries[i];
    std::copy(warped_corners.begin(), warped_corners.end(), truth.corners.begin());
    truth.box = cv::boundingRect(warped_corners) & cv::Rect(0, 0, options.width, options.height);
    out.texts.push_back(truth);
  }
  return out;
}

}  // namespace contextslam::eval
