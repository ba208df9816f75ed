#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include "eval/search_run.h"

namespace contextslam::eval {

// search.png: the robot's final context map, its aisles green and numbered in detection order,
// the context that matched a wanted product red (other context grey), the path it believes it
// drove blue, and each product where it was found (an orange ring and its name). 'scale'
// pixels per map cell.
cv::Mat SearchPicture(const SearchRun& run, const mapping::OccupancyGrid& grid,
                      const std::vector<mapping::ContextLandmark>& landmarks,
                      const std::vector<frontend::StampedPose>& driven, int scale = 3);

// SearchPicture(...) encoded as PNG bytes.
std::string EncodeSearchPicture(const cv::Mat& picture);

}  // namespace contextslam::eval
