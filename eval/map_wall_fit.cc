#include "eval/map_wall_fit.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace contextslam::eval {
namespace {

// Whether points lie within a tolerance of a wall, on a grid 'kStepM' fine over the world.
class NearWallMask {
 public:
  static constexpr double kStepM = 0.01;

  NearWallMask(const WallBitmap& walls, double tolerance_m) : origin_(walls.origin_m) {
    width_ = static_cast<int>(std::ceil(walls.WidthM() / kStepM));
    height_ = static_cast<int>(std::ceil(walls.HeightM() / kStepM));
    near_.assign(static_cast<std::size_t>(width_) * height_, 0);
    const int reach = static_cast<int>(std::ceil(tolerance_m / kStepM)) + 1;
    const int per_cell = static_cast<int>(std::round(walls.resolution_m / kStepM));
    for (int iy = 0; iy < walls.height; ++iy) {
      for (int ix = 0; ix < walls.width; ++ix) {
        if (!walls.IsWallCell(ix, iy)) continue;
        const Eigen::Vector2d low = walls.resolution_m * Eigen::Vector2d(ix, iy);
        const Eigen::Vector2d high = low + Eigen::Vector2d::Constant(walls.resolution_m);
        for (int y = iy * per_cell - reach; y < (iy + 1) * per_cell + reach; ++y) {
          for (int x = ix * per_cell - reach; x < (ix + 1) * per_cell + reach; ++x) {
            if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
            const Eigen::Vector2d p = kStepM * Eigen::Vector2d(x + 0.5, y + 0.5);
            if ((p - p.cwiseMax(low).cwiseMin(high)).norm() <= tolerance_m) {
              near_[static_cast<std::size_t>(y) * width_ + x] = 1;
            }
          }
        }
      }
    }
  }

  bool Near(const Eigen::Vector2d& world_m) const {
    const Eigen::Vector2d q = (world_m - origin_) / kStepM;
    const int x = static_cast<int>(std::floor(q.x())), y = static_cast<int>(std::floor(q.y()));
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return false;
    return near_[static_cast<std::size_t>(y) * width_ + x] != 0;
  }

 private:
  Eigen::Vector2d origin_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> near_;
};

std::size_t OffWalls(const std::vector<Eigen::Vector2d>& cells, const frontend::Pose2& motion,
                     const NearWallMask& mask) {
  std::size_t off = 0;
  for (const Eigen::Vector2d& c : cells) off += mask.Near(motion.TransformPoint(c)) ? 0 : 1;
  return off;
}

}  // namespace

MapWallFit FitMapToWalls(const frontend::GreyImage& map, double resolution_m, const Eigen::Vector2d& origin,
                         const World& world, double tolerance_m) {
  std::vector<Eigen::Vector2d> cells;
  for (int row = 0; row < map.height; ++row) {
    for (int column = 0; column < map.width; ++column) {
      if (map.At(column, row) != 0) continue;
      cells.push_back(origin + resolution_m * Eigen::Vector2d(column + 0.5, map.height - 1 - row + 0.5));
    }
  }
  const NearWallMask mask(world.walls, tolerance_m);
  // Coarse to fine over the rigid motions about the robot's start.
  const Eigen::Vector2d pivot = world.robot.start.Translation();
  auto motion = [&](double dx, double dy, double dtheta) {
    const frontend::Pose2 rotate(pivot.x(), pivot.y(), dtheta);
    return frontend::Pose2(dx, dy, 0.0).Compose(rotate).Compose(frontend::Pose2(-pivot.x(), -pivot.y(), 0.0));
  };
  double best_x = 0.0, best_y = 0.0, best_theta = 0.0;
  std::size_t best = OffWalls(cells, motion(0, 0, 0), mask);
  const double deg = M_PI / 180.0;
  for (const auto& [span_m, step_m, span_rad, step_rad] : {std::array<double, 4>{0.5, 0.05, 2.0 * deg, 0.25 * deg},
                                                           std::array<double, 4>{0.05, 0.01, 0.25 * deg, 0.05 * deg}}) {
    const double cx = best_x, cy = best_y, ct = best_theta;
    for (double t = ct - span_rad; t <= ct + span_rad + 1e-12; t += step_rad) {
      for (double y = cy - span_m; y <= cy + span_m + 1e-12; y += step_m) {
        for (double x = cx - span_m; x <= cx + span_m + 1e-12; x += step_m) {
          const std::size_t off = OffWalls(cells, motion(x, y, t), mask);
          if (off < best) {
            best = off;
            best_x = x, best_y = y, best_theta = t;
          }
        }
      }
    }
  }
  MapWallFit fit;
  fit.occupied = cells.size();
  fit.off_walls = best;
  fit.alignment = motion(best_x, best_y, best_theta);
  return fit;
}

frontend::Result<MapWallFit> FitMapFileToWalls(const std::string& map_yaml, const World& world, double tolerance_m) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(map_yaml);
  } catch (const YAML::Exception& e) {
    return frontend::InputError{map_yaml, 0, std::string("cannot read the map description: ") + e.what()};
  }
  if (!root["image"] || !root["resolution"] || !root["origin"] || root["origin"].size() < 2) {
    return frontend::InputError{map_yaml, 0, "not a map description (needs image, resolution and origin)"};
  }
  const std::filesystem::path image = std::filesystem::path(map_yaml).parent_path() / root["image"].as<std::string>();
  auto pgm = frontend::ReadPgm(image.string());
  if (!pgm) return pgm.error();
  const Eigen::Vector2d origin(root["origin"][0].as<double>(), root["origin"][1].as<double>());
  return FitMapToWalls(pgm.value(), root["resolution"].as<double>(), origin, world, tolerance_m);
}

}  // namespace contextslam::eval
