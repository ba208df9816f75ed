#pragma once

#include <random>
#include <vector>

#include "eval/wall_bitmap.h"
#include "eval/world.h"
#include "frontend/context_observation.h"
#include "frontend/pose2.h"

namespace contextslam::eval {

// The simulated context camera of Section 5.1: a text landmark is observed when it is within
// max_range and max_bearing of the robot's heading and in line of sight (eval/visibility.h).
// Each observation's range and bearing get zero-mean Gaussian noise (sigma_r, sigma_theta);
// the position is reported in the robot frame (x forward, y left, z up = the landmark's height).
// With false_rate, a frame holds one extra detection of random text at a random visible point;
// with misread_rate, a detection has one character replaced by another.
class ContextCamera {
 public:
  ContextCamera(std::vector<TextLandmark> landmarks, const ContextSettings& settings);

  // Indices of the landmarks visible from the robot at 'robot_pose' (world frame), in order.
  std::vector<std::size_t> VisibleLandmarks(const WallBitmap& walls, const frontend::Pose2& robot_pose) const;

  // One camera frame at 'timestamp_s'.
  std::vector<frontend::ContextObservation> Observe(const WallBitmap& walls, const frontend::Pose2& robot_pose,
                                                    double timestamp_s, std::mt19937_64& rng) const;

  const std::vector<TextLandmark>& landmarks() const { return landmarks_; }

 private:
  std::vector<TextLandmark> landmarks_;
  ContextSettings settings_;
};

// Characters of random and misread text.
constexpr char kTextAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";

// A random text of 'length' characters from kTextAlphabet.
std::string RandomText(int length, std::mt19937_64& rng);

// 'text' with one character (chosen at random) replaced by a different one from kTextAlphabet.
std::string Misread(const std::string& text, std::mt19937_64& rng);

}  // namespace contextslam::eval
