#pragma once

// A small world for the simulator tests: 10 x 6 m at 0.05 m per cell, a 0.2 m border wall and
// an inner wall at x in [5.0, 5.2] from the bottom up to y = 4 (a passage above it).

#include <filesystem>
#include <fstream>
#include <string>

#include "eval/world.h"

namespace contextslam::eval::testing {

constexpr double kTinyResolutionM = 0.05;
constexpr int kTinyWidth = 200;   // 10 m
constexpr int kTinyHeight = 120;  // 6 m

inline bool TinyIsWall(int ix, int iy) {
  const bool border = ix < 4 || iy < 4 || ix >= kTinyWidth - 4 || iy >= kTinyHeight - 4;
  const bool inner = ix >= 100 && ix < 104 && iy < 80;  // x in [5.0, 5.2], y < 4.0
  return border || inner;
}

inline WallBitmap TinyWalls() {
  WallBitmap walls;
  walls.width = kTinyWidth;
  walls.height = kTinyHeight;
  walls.resolution_m = kTinyResolutionM;
  walls.occupied.resize(kTinyWidth * kTinyHeight);
  for (int iy = 0; iy < kTinyHeight; ++iy) {
    for (int ix = 0; ix < kTinyWidth; ++ix) walls.occupied[iy * kTinyWidth + ix] = TinyIsWall(ix, iy) ? 1 : 0;
  }
  return walls;
}

// Writes the tiny bitmap as 'dir'/tiny.pgm (image row 0 at the top).
inline void WriteTinyPgm(const std::filesystem::path& dir) {
  std::ofstream out(dir / "tiny.pgm", std::ios::binary);
  out << "P5\n" << kTinyWidth << " " << kTinyHeight << "\n255\n";
  for (int row = 0; row < kTinyHeight; ++row) {
    for (int ix = 0; ix < kTinyWidth; ++ix) out.put(static_cast<char>(TinyIsWall(ix, kTinyHeight - 1 - row) ? 0 : 254));
  }
}

// A valid world file for the tiny bitmap; tests change one thing in it at a time.
inline std::string TinyWorldYaml() {
  return "version: 1\n"
         "image: tiny.pgm\n"
         "resolution: 0.05\n"
         "origin: [0.0, 0.0]\n"
         "robot:\n"
         "  start: [1.0, 1.0, 0.0]\n"
         "  radius: 0.25\n"
         "  speed: 0.5\n"
         "routes:\n"
         "  - [[4.0, 1.0], [4.0, 5.0], [8.0, 5.0], [8.0, 1.0]]\n"
         "landmarks:\n"
         "  - {text: \"EXIT\", x: 3.0, y: 0.2, z: 2.0}\n"
         "random_landmarks: {count: 3, length: 6}\n"
         "signs:\n"
         "  - {x: 2.0, y: 3.0, z: 2.7, yaw: 1.5708, texts: [\"TEA\", \"PASTA\"]}\n"
         "products:\n"
         "  - {name: \"tea\", category: \"TEA\", tag: 3, x: 1.2, y: 4.0}\n"
         "people:\n"
         "  - {type: circle, center: [2.5, 3.0], radius: 0.6, speed: 0.8}\n"
         "  - {type: walker, waypoints: [[6.0, 2.0], [6.0, 5.0]], speed: 1.0}\n"
         "random_people: {count: 2, max_radius: 0.5, max_speed: 1.0}\n"
         "sensors:\n"
         "  lidar: {fov: 4.712, beams: 271, max_range: 10.0, sigma: 0.01, rate: 10.0}\n"
         "  odometry: {alpha: [0.05, 0.01, 0.05, 0.01]}\n"
         "  context: {max_range: 3.0, max_bearing: 1.0, sigma_r: 0.015, sigma_theta: 0.025, rate: 2.0,\n"
         "            false_rate: 0.0, misread_rate: 0.0}\n"
         "  product_camera: {max_range: 1.5, max_bearing: 0.6}\n";
}

// A fresh folder under the system's temporary folder.
inline std::filesystem::path MakeTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("contextslam_eval_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace contextslam::eval::testing
