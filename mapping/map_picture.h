#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "frontend/pose2.h"
#include "mapping/grid_image.h"

namespace contextslam::mapping {

// A trajectory to draw over a map, in world coordinates.
struct PictureTrajectory {
  std::vector<frontend::Pose2> poses;
  std::array<std::uint8_t, 3> rgb = {30, 100, 220};
  std::string label;
};

// A text landmark to mark on a map, in world coordinates.
struct PictureLandmark {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  std::string text;
};

// The map as a person looks at it: walls black, free space white, unknown grey, each
// trajectory a coloured line (start green dot, end red dot), landmarks as orange diamonds with
// their text, a legend and a scale bar. Small maps are enlarged so details stay visible, maps
// longer than 4096 cells reduced (a pixel showing a wall if any of its cells is one).
// Returns the PNG file's bytes.
std::string RenderMapPng(const GridImage& image, const std::vector<PictureTrajectory>& trajectories,
                         const std::vector<PictureLandmark>& landmarks, const std::string& title);

}  // namespace contextslam::mapping
