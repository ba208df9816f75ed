#include "eval/world_render.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "frontend/png_writer.h"

namespace contextslam::eval {
namespace {

const cv::Scalar kRouteColours[] = {{200, 60, 30},  {40, 160, 40},  {30, 30, 210},
                                    {160, 40, 160}, {20, 140, 200}, {120, 120, 0}};  // BGR
const cv::Scalar kLandmarkColour(200, 90, 0);
const cv::Scalar kSignColour(180, 0, 200);
const cv::Scalar kProductColour(40, 150, 0);
const cv::Scalar kPersonColour(0, 140, 255);

// Maps world metres to picture pixels (y up in the world, down in the picture).
struct Canvas {
  cv::Mat image;
  double pixels_per_m = 40.0;
  Eigen::Vector2d origin_m;
  cv::Point ToPixel(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::lround((p.x() - origin_m.x()) * pixels_per_m)),
            static_cast<int>(std::lround(image.rows - (p.y() - origin_m.y()) * pixels_per_m))};
  }
  void Text(const std::string& text, cv::Point at, const cv::Scalar& colour, double scale = 0.35) {
    cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
    cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
  }
};

void DrawWalls(const WallBitmap& walls, Canvas* canvas) {
  cv::Mat bitmap(walls.height, walls.width, CV_8UC3);
  for (int iy = 0; iy < walls.height; ++iy) {
    for (int ix = 0; ix < walls.width; ++ix) {
      const bool wall = walls.IsWallCell(ix, iy);
      bitmap.at<cv::Vec3b>(walls.height - 1 - iy, ix) = wall ? cv::Vec3b(30, 30, 30) : cv::Vec3b(255, 255, 255);
    }
  }
  cv::resize(bitmap, canvas->image, canvas->image.size(), 0, 0, cv::INTER_NEAREST);
}

void DrawPeople(const std::vector<PersonPath>& people, Canvas* c) {
  for (const PersonPath& p : people) {
    if (p.type == PersonPath::Type::kCircle) {
      cv::circle(c->image, c->ToPixel(p.center_m), std::max(1, static_cast<int>(p.radius_m * c->pixels_per_m)),
                 kPersonColour, 1, cv::LINE_AA);
      cv::circle(c->image, c->ToPixel(p.center_m), 2, kPersonColour, cv::FILLED);
    } else {
      for (std::size_t k = 1; k < p.waypoints_m.size(); ++k) {
        cv::line(c->image, c->ToPixel(p.waypoints_m[k - 1]), c->ToPixel(p.waypoints_m[k]), kPersonColour, 2,
                 cv::LINE_AA);
      }
      for (const auto& w : p.waypoints_m) cv::circle(c->image, c->ToPixel(w), 4, kPersonColour, cv::FILLED);
      c->Text("walker", c->ToPixel(p.waypoints_m.front()) + cv::Point(5, -5), kPersonColour);
    }
  }
}

void DrawRoutes(const World& world, Canvas* c) {
  for (std::size_t k = 0; k < world.routes.size(); ++k) {
    const cv::Scalar colour = kRouteColours[k % (sizeof(kRouteColours) / sizeof(kRouteColours[0]))];
    const auto& route = world.routes[k];
    // Offset each route by a few pixels so that overlapping routes stay distinguishable.
    const cv::Point shift(static_cast<int>(2 * k) - 3, static_cast<int>(2 * k) - 3);
    cv::Point previous = c->ToPixel(world.robot.start.Translation()) + shift;
    for (const auto& w : route) {
      const cv::Point p = c->ToPixel(w) + shift;
      cv::line(c->image, previous, p, colour, 2, cv::LINE_AA);
      previous = p;
    }
    // Labels stack beside the start, where every route begins.
    cv::Point label = c->ToPixel(world.robot.start.Translation()) + cv::Point(12, -20 - 16 * static_cast<int>(k));
    label.x = std::clamp(label.x, 2, c->image.cols - 70);
    label.y = std::clamp(label.y, 30, c->image.rows - 4);
    c->Text("route " + std::to_string(k), label, colour, 0.45);
  }
  const Eigen::Vector2d start = world.robot.start.Translation();
  const Eigen::Vector2d tip =
      start + 0.6 * Eigen::Vector2d(std::cos(world.robot.start.theta_rad), std::sin(world.robot.start.theta_rad));
  cv::arrowedLine(c->image, c->ToPixel(start), c->ToPixel(tip), cv::Scalar(0, 0, 0), 2, cv::LINE_AA, 0, 0.3);
  cv::circle(c->image, c->ToPixel(world.robot.home_m), 7, cv::Scalar(0, 160, 0), 2, cv::LINE_AA);
  c->Text("H", c->ToPixel(world.robot.home_m) + cv::Point(-4, 4), cv::Scalar(0, 120, 0), 0.4);
}

void DrawTexts(const World& world, const Population& population, Canvas* c) {
  // Sign texts are drawn with their sign, the other landmarks as dots.
  std::size_t sign_texts = 0;
  for (const Sign& s : world.signs) sign_texts += s.texts.size();
  const std::size_t listed = world.landmarks.size();
  for (std::size_t i = 0; i < population.landmarks.size(); ++i) {
    if (i >= listed && i < listed + sign_texts) continue;
    const TextLandmark& l = population.landmarks[i];
    const cv::Point p = c->ToPixel(l.position_m.head<2>());
    cv::circle(c->image, p, 3, kLandmarkColour, cv::FILLED, cv::LINE_AA);
    c->Text(l.text, p + cv::Point(4, -3), kLandmarkColour, 0.3);
  }
  for (const Sign& s : world.signs) {
    // The sign board is 0.9 m wide, across its face normal.
    const Eigen::Vector2d centre = s.position_m.head<2>();
    const Eigen::Vector2d across(-std::sin(s.yaw_rad), std::cos(s.yaw_rad));
    cv::line(c->image, c->ToPixel(centre - 0.45 * across), c->ToPixel(centre + 0.45 * across), kSignColour, 4,
             cv::LINE_AA);
    cv::Point at = c->ToPixel(centre) + cv::Point(6, -6 * static_cast<int>(s.texts.size()));
    for (const std::string& text : s.texts) {
      c->Text(text, at, kSignColour, 0.32);
      at.y += 11;
    }
  }
  for (const Product& p : world.products) {
    const cv::Point at = c->ToPixel(p.position_m);
    cv::rectangle(c->image, at - cv::Point(3, 3), at + cv::Point(3, 3), kProductColour, cv::FILLED);
    c->Text(std::to_string(p.tag), at + cv::Point(4, 4), kProductColour, 0.28);
  }
}

}  // namespace

std::string RenderWorldPng(const World& world, const Population& population) {
  const WallBitmap& walls = world.walls;
  Canvas canvas;
  canvas.pixels_per_m = std::clamp(1200.0 / std::max(walls.WidthM(), walls.HeightM()), 30.0, 120.0);
  canvas.origin_m = walls.origin_m;
  const int width = std::max(1, static_cast<int>(std::lround(walls.WidthM() * canvas.pixels_per_m)));
  const int height = std::max(1, static_cast<int>(std::lround(walls.HeightM() * canvas.pixels_per_m)));
  canvas.image = cv::Mat(height, width, CV_8UC3);
  DrawWalls(walls, &canvas);
  DrawPeople(population.people, &canvas);
  DrawRoutes(world, &canvas);
  DrawTexts(world, population, &canvas);
  canvas.Text(world.name + "  (" + std::to_string(population.people.size()) + " people, " +
                  std::to_string(population.landmarks.size()) + " texts, " + std::to_string(world.routes.size()) +
                  " routes)",
              cv::Point(8, 18), cv::Scalar(0, 0, 0), 0.5);
  return frontend::EncodePng(canvas.image.data, canvas.image.cols, canvas.image.rows, 3, canvas.image.step, true);
}

}  // namespace contextslam::eval
