#pragma once

// What the parts of SearchRobot (search_robot.cc, search_robot_aisle_search.cc) share.

#include <cstdio>
#include <string>

#include <Eigen/Core>

#include "search/traversability.h"

namespace contextslam::search::robot_support {

// The traversable point nearest 'p' within half a metre, or 'p' itself.
inline Eigen::Vector2d Snapped(const TraversabilityMap& map, const Eigen::Vector2d& p) {
  Eigen::Vector2d out = p;
  if (!map.IsTraversable(p)) map.NearestTraversable(p, 0.5, &out);
  return out;
}

inline std::string Text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

inline std::string Point(const Eigen::Vector2d& p) { return "(" + Text(p.x()) + ", " + Text(p.y()) + ")"; }

}  // namespace contextslam::search::robot_support
