#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "frontend/input_error.h"

namespace contextslam::frontend::perception {

// Reads a colour image (any format OpenCV reads; grey images become three equal channels), as
// 8-bit BGR. Errors: missing file, not a readable image.
Result<cv::Mat> ReadColourImage(const std::string& path);

// Reads a registered depth image: one 16-bit channel in millimetres, 0 where there is no
// reading (the OpenNI / RealSense / TUM RGB-D convention). Errors: missing file, not a
// readable image, not 16-bit single-channel.
Result<cv::Mat> ReadDepthImage(const std::string& path);

}  // namespace contextslam::frontend::perception
