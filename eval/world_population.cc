#include "eval/world_population.h"

#include <cmath>
#include <deque>
#include <set>

#include <opencv2/imgproc.hpp>

#include "eval/context_camera.h"

namespace contextslam::eval {
namespace {

constexpr int kCentreTries = 400;
constexpr int kRadiusTries = 50;

// Free cells reachable from 'start' through 4-connected free cells (1 = reachable).
std::vector<std::uint8_t> ReachableCells(const WallBitmap& walls, const Eigen::Vector2d& start) {
  std::vector<std::uint8_t> reached(walls.occupied.size(), 0);
  const Eigen::Vector2i s = walls.CellOf(start);
  if (!walls.Contains(s.x(), s.y()) || walls.IsWallCell(s.x(), s.y())) return reached;
  std::deque<Eigen::Vector2i> queue{s};
  reached[static_cast<std::size_t>(s.y()) * walls.width + s.x()] = 1;
  while (!queue.empty()) {
    const Eigen::Vector2i c = queue.front();
    queue.pop_front();
    for (const Eigen::Vector2i& d :
         {Eigen::Vector2i(1, 0), Eigen::Vector2i(-1, 0), Eigen::Vector2i(0, 1), Eigen::Vector2i(0, -1)}) {
      const Eigen::Vector2i n = c + d;
      if (!walls.Contains(n.x(), n.y()) || walls.IsWallCell(n.x(), n.y())) continue;
      auto& r = reached[static_cast<std::size_t>(n.y()) * walls.width + n.x()];
      if (!r) {
        r = 1;
        queue.push_back(n);
      }
    }
  }
  return reached;
}

// Distance in metres from each cell centre to the nearest wall cell (0 on walls, and for cells
// not reachable).
std::vector<float> Clearance(const WallBitmap& walls, const std::vector<std::uint8_t>& reachable) {
  cv::Mat free(walls.height, walls.width, CV_8U);
  for (int iy = 0; iy < walls.height; ++iy) {
    for (int ix = 0; ix < walls.width; ++ix) {
      free.at<std::uint8_t>(iy, ix) = reachable[static_cast<std::size_t>(iy) * walls.width + ix] ? 255 : 0;
    }
  }
  cv::Mat distance;
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<float> clearance(walls.occupied.size());
  for (int iy = 0; iy < walls.height; ++iy) {
    for (int ix = 0; ix < walls.width; ++ix) {
      clearance[static_cast<std::size_t>(iy) * walls.width + ix] =
          distance.at<float>(iy, ix) * static_cast<float>(walls.resolution_m);
    }
  }
  return clearance;
}

}  // namespace

Population PopulateWorld(const World& world, std::mt19937_64& rng) {
  Population population;
  population.landmarks = world.landmarks;
  for (const Sign& sign : world.signs) {
    for (const std::string& text : sign.texts) population.landmarks.push_back({text, sign.position_m});
  }
  population.people = world.people;
  if (world.random_landmarks.count == 0 && world.random_people.count == 0) return population;

  const WallBitmap& walls = world.walls;
  const std::vector<std::uint8_t> reachable = ReachableCells(walls, world.robot.start.Translation());
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  // Random landmarks: on free cells that touch a wall.
  std::vector<Eigen::Vector2i> wall_side;
  for (int iy = 0; iy < walls.height; ++iy) {
    for (int ix = 0; ix < walls.width; ++ix) {
      if (!reachable[static_cast<std::size_t>(iy) * walls.width + ix]) continue;
      if (walls.IsWallCell(ix + 1, iy) || walls.IsWallCell(ix - 1, iy) || walls.IsWallCell(ix, iy + 1) ||
          walls.IsWallCell(ix, iy - 1)) {
        wall_side.emplace_back(ix, iy);
      }
    }
  }
  std::set<std::string> texts;
  for (const auto& l : population.landmarks) texts.insert(l.text);
  if (!wall_side.empty()) {
    std::uniform_int_distribution<std::size_t> pick(0, wall_side.size() - 1);
    for (int i = 0; i < world.random_landmarks.count; ++i) {
      std::string text;
      do {
        text = RandomText(world.random_landmarks.length, rng);
      } while (!texts.insert(text).second);
      const Eigen::Vector2i cell = wall_side[pick(rng)];
      const Eigen::Vector2d p = walls.CellCenter(cell.x(), cell.y());
      population.landmarks.push_back({text, {p.x(), p.y(), 1.0 + uniform(rng)}});
    }
  }

  // Random people: circles that keep clear of walls all the way round.
  if (world.random_people.count == 0) return population;
  const std::vector<float> clearance = Clearance(walls, reachable);
  std::vector<Eigen::Vector2i> open_cells;
  for (int iy = 0; iy < walls.height; ++iy) {
    for (int ix = 0; ix < walls.width; ++ix) {
      if (clearance[static_cast<std::size_t>(iy) * walls.width + ix] >= kPersonClearanceM)
        open_cells.emplace_back(ix, iy);
    }
  }
  if (open_cells.empty()) return population;
  auto clear_at = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2i c = walls.CellOf(p);
    return walls.Contains(c.x(), c.y()) &&
           clearance[static_cast<std::size_t>(c.y()) * walls.width + c.x()] >= kPersonClearanceM;
  };
  std::uniform_int_distribution<std::size_t> pick(0, open_cells.size() - 1);
  for (int i = 0; i < world.random_people.count; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < kRadiusTries && !placed; ++attempt) {
      PersonPath p;
      p.type = PersonPath::Type::kCircle;
      p.radius_m = world.random_people.max_radius_m * (1.0 - uniform(rng));  // (0, max]
      p.speed_mps = world.random_people.max_speed_mps * (1.0 - uniform(rng));
      p.phase_rad = 2.0 * M_PI * uniform(rng);
      const int samples = std::max(8, static_cast<int>(std::ceil(2.0 * M_PI * p.radius_m / walls.resolution_m)));
      for (int t = 0; t < kCentreTries && !placed; ++t) {
        const Eigen::Vector2i cell = open_cells[pick(rng)];
        p.center_m = walls.CellCenter(cell.x(), cell.y());
        placed = true;
        for (int k = 0; k < samples && placed; ++k) {
          const double a = 2.0 * M_PI * k / samples;
          placed = clear_at(p.center_m + p.radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
        }
      }
      if (placed) population.people.push_back(p);
    }
  }
  return population;
}

}  // namespace contextslam::eval
