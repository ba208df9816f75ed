#include "mapping/map_picture.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "frontend/png_writer.h"

namespace contextslam::mapping {
namespace {

constexpr int kTargetSizePx = 1000;  // enlarge until the longer side reaches about this
constexpr int kMaxScale = 8;
// A map longer than this is drawn reduced by a whole factor: a building seen by a long-range
// laser would otherwise be a picture of hundreds of MB to draw and a PNG nobody can open.
constexpr int kMaxSizePx = 4096;

// 'image' reduced by 'factor': each pixel a block of factor × factor cells, occupied if any of
// them is, else free if any is, else unknown, so that walls a cell thick stay drawn.
cv::Mat Reduced(const GridImage& image, int factor) {
  cv::Mat reduced((image.height + factor - 1) / factor, (image.width + factor - 1) / factor, CV_8UC1,
                  cv::Scalar(GridImage::kUnknown));
  for (int r = 0; r < image.height; ++r) {
    auto* out = reduced.ptr<std::uint8_t>(r / factor);
    for (int c = 0; c < image.width; ++c) {
      const std::uint8_t v = image.At(c, r);
      std::uint8_t& o = out[c / factor];
      if (v == GridImage::kOccupied || (v == GridImage::kFree && o != GridImage::kOccupied)) o = v;
    }
  }
  return reduced;
}

cv::Scalar Bgr(const std::array<std::uint8_t, 3>& rgb) { return {double(rgb[2]), double(rgb[1]), double(rgb[0])}; }

// A round number of metres that is about a fifth of the map's width.
double ScaleBarLength(double width_m) {
  double length = 1.0;
  for (const double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    if (candidate <= width_m / 5.0) length = candidate;
  }
  return length;
}

}  // namespace

std::string RenderMapPng(const GridImage& image, const std::vector<PictureTrajectory>& trajectories,
                         const std::vector<PictureLandmark>& landmarks, const std::string& title) {
  const int longer = std::max(image.width, image.height);
  const int enlarge = std::clamp(kTargetSizePx / std::max(1, longer), 1, kMaxScale);
  const int reduce = std::max(1, (longer + kMaxSizePx - 1) / kMaxSizePx);
  const double scale = reduce > 1 ? 1.0 / reduce : enlarge;  // picture pixels per cell
  cv::Mat grey = reduce > 1
                     ? Reduced(image, reduce)
                     : cv::Mat(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat shades;
  // Unknown lighter than map_server's 205 so that walls and free space stand out.
  cv::Mat lookup(1, 256, CV_8U);
  for (int v = 0; v < 256; ++v) {
    lookup.at<std::uint8_t>(v) = v == GridImage::kOccupied ? 0 : v == GridImage::kFree ? 255 : 215;
  }
  cv::LUT(grey, lookup, shades);
  cv::Mat enlarged = shades;  // a large map is drawn at one pixel a cell: no copy
  if (enlarge > 1) cv::resize(shades, enlarged, cv::Size(), enlarge, enlarge, cv::INTER_NEAREST);
  const int header_px = 28;
  cv::Mat canvas(enlarged.rows + header_px, enlarged.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::cvtColor(enlarged, canvas(cv::Rect(0, header_px, enlarged.cols, enlarged.rows)), cv::COLOR_GRAY2BGR);

  auto to_canvas = [&](const frontend::Pose2& pose) {
    const Eigen::Vector2d p = image.WorldToPixel(pose.Translation()) * scale;
    return cv::Point2d(p.x(), p.y() + header_px);
  };
  // Sub-pixel anti-aliased lines: OpenCV takes fixed-point coordinates with 'shift' bits.
  constexpr int kShift = 3;
  auto fixed = [](const cv::Point2d& p) {
    return cv::Point(cvRound(p.x * (1 << kShift)), cvRound(p.y * (1 << kShift)));
  };
  const int thickness = std::max(1, enlarge / 2);
  int legend_x = 8;
  for (const auto& trajectory : trajectories) {
    const cv::Scalar colour = Bgr(trajectory.rgb);
    for (std::size_t i = 1; i < trajectory.poses.size(); ++i) {
      cv::line(canvas, fixed(to_canvas(trajectory.poses[i - 1])), fixed(to_canvas(trajectory.poses[i])), colour,
               thickness, cv::LINE_AA, kShift);
    }
    if (!trajectory.poses.empty()) {
      cv::circle(canvas, to_canvas(trajectory.poses.front()), 3 + thickness, cv::Scalar(40, 170, 40), cv::FILLED,
                 cv::LINE_AA);
      cv::circle(canvas, to_canvas(trajectory.poses.back()), 3 + thickness, cv::Scalar(40, 40, 220), cv::FILLED,
                 cv::LINE_AA);
    }
    if (!trajectory.label.empty()) {
      cv::line(canvas, {legend_x, 20}, {legend_x + 20, 20}, colour, 3, cv::LINE_AA);
      cv::putText(canvas, trajectory.label, {legend_x + 26, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
                  cv::LINE_AA);
      legend_x += 40 + 9 * static_cast<int>(trajectory.label.size());
    }
  }
  // Texts of landmarks that sit together (the categories of one sign, a text mapped twice) go
  // in one column under the first of them, one per line, instead of over each other.
  struct LabelColumn {
    cv::Point2d anchor;
    int lines = 0;
  };
  std::vector<LabelColumn> columns;
  for (const PictureLandmark& landmark : landmarks) {
    const cv::Point2d c = to_canvas(frontend::Pose2(landmark.position_m.x(), landmark.position_m.y(), 0.0));
    const int r = 4 + thickness;
    const std::vector<cv::Point> diamond = {
        cv::Point(cvRound(c.x), cvRound(c.y - r)), cv::Point(cvRound(c.x + r), cvRound(c.y)),
        cv::Point(cvRound(c.x), cvRound(c.y + r)), cv::Point(cvRound(c.x - r), cvRound(c.y))};
    cv::fillConvexPoly(canvas, diamond, cv::Scalar(0, 140, 255), cv::LINE_AA);
    auto column = std::find_if(columns.begin(), columns.end(), [&](const LabelColumn& col) {
      return std::hypot(col.anchor.x - c.x, col.anchor.y - c.y) < 30.0;
    });
    if (column == columns.end()) column = columns.insert(columns.end(), LabelColumn{c, 0});
    const cv::Point at(cvRound(column->anchor.x + r + 2), cvRound(column->anchor.y + 4 + 13 * column->lines));
    ++column->lines;
    cv::putText(canvas, landmark.text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
    cv::putText(canvas, landmark.text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 90, 200), 1, cv::LINE_AA);
  }
  cv::putText(canvas, title, {legend_x + 10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(60, 60, 60), 1,
              cv::LINE_AA);

  // Scale bar, bottom left.
  const double bar_m = ScaleBarLength(image.width * image.resolution_m);
  const int bar_px = static_cast<int>(std::lround(bar_m / image.resolution_m * scale));
  const cv::Point bar_start(10, canvas.rows - 12);
  cv::rectangle(canvas, bar_start + cv::Point(-4, -20), bar_start + cv::Point(bar_px + 50, 6),
                cv::Scalar(255, 255, 255), cv::FILLED);
  cv::line(canvas, bar_start, bar_start + cv::Point(bar_px, 0), cv::Scalar(0, 0, 0), 3);
  cv::putText(canvas, std::to_string(static_cast<int>(bar_m)) + " m", bar_start + cv::Point(bar_px + 6, 4),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);

  return frontend::EncodePng(canvas.data, canvas.cols, canvas.rows, 3, canvas.step, true);
}

}  // namespace contextslam::mapping
