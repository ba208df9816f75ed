#include "eval/search_picture.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "frontend/png_writer.h"
#include "mapping/grid_image.h"

namespace contextslam::eval {
namespace {

const cv::Scalar kAisleColour(60, 170, 60);
const cv::Scalar kMatchedColour(40, 40, 220);
const cv::Scalar kContextColour(150, 150, 150);
const cv::Scalar kPathColour(200, 110, 30);
const cv::Scalar kProductColour(0, 140, 255);

}  // namespace

cv::Mat SearchPicture(const SearchRun& run, const mapping::OccupancyGrid& grid,
                      const std::vector<mapping::ContextLandmark>& landmarks,
                      const std::vector<frontend::StampedPose>& driven, int scale) {
  mapping::GridImageOptions options;
  options.margin_cells = 20;
  const mapping::GridImage image = mapping::RenderGridImage(grid, options);
  cv::Mat grey(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat picture;
  cv::resize(grey, picture, cv::Size(), scale, scale, cv::INTER_NEAREST);
  cv::cvtColor(picture, picture, cv::COLOR_GRAY2BGR);
  const auto pixel = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d q = image.WorldToPixel(p) * scale;
    return cv::Point(static_cast<int>(q.x()), static_cast<int>(q.y()));
  };
  for (const search::Aisle& aisle : run.aisles) {
    std::vector<cv::Point> outline;
    for (const Eigen::Vector2d& p : aisle.polygon_m) outline.push_back(pixel(p));
    if (outline.size() >= 3) cv::polylines(picture, outline, true, kAisleColour, 2);
    cv::line(picture, pixel(aisle.entrance_a_m), pixel(aisle.entrance_b_m), kAisleColour, 1);
    const cv::Point label = pixel(0.5 * (aisle.entrance_a_m + aisle.entrance_b_m));
    cv::putText(picture, std::to_string(aisle.id), label, cv::FONT_HERSHEY_SIMPLEX, 0.6, kAisleColour, 2);
  }
  for (std::size_t i = 1; i < driven.size(); ++i) {
    cv::line(picture, pixel(driven[i - 1].pose.Translation()), pixel(driven[i].pose.Translation()), kPathColour, 1);
  }
  for (const mapping::ContextLandmark& landmark : landmarks) {
    const bool matched =
        std::find(run.matched_texts.begin(), run.matched_texts.end(), landmark.text) != run.matched_texts.end();
    const cv::Scalar colour = matched ? kMatchedColour : kContextColour;
    cv::circle(picture, pixel(landmark.mean_m), 3, colour, cv::FILLED);
    if (matched)
      cv::putText(picture, landmark.text, pixel(landmark.mean_m) + cv::Point(4, -4), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                  colour, 1);
  }
  for (const search::ProductOutcome& product : run.products) {
    if (!product.found) continue;
    cv::circle(picture, pixel(product.position_m), 6, kProductColour, 2);
    cv::putText(picture, product.name, pixel(product.position_m) + cv::Point(7, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                kProductColour, 1);
  }
  return picture;
}

std::string EncodeSearchPicture(const cv::Mat& picture) {
  return frontend::EncodePng(picture.data, picture.cols, picture.rows, 3, picture.step, true);
}

}  // namespace contextslam::eval
