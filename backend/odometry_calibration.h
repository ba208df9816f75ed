#pragma once

#include <cstddef>
#include <vector>

#include "frontend/sensor_frame.h"
#include "frontend/trajectory_io.h"

namespace contextslam::backend {

struct RelativeEdgeNoise;

// How many times the odometry's translational noise exceeds 'noise' on this log: between
// consecutive keyframes, the wheel odometry's motion against the filter's, the difference
// whitened by the odometry noise model; the scale is √(median(|e|²) / 2 ln 2), the median of
// χ² with two degrees of freedom being 2 ln 2 (a median, so that the filter's own slips along
// corridors do not count). The filter's error enters the difference too, so this errs on the
// side of a noisier odometry. 1 with fewer than 'min_pairs' keyframe pairs.
double OdometryTranslationNoiseScale(const std::vector<frontend::SensorFrame>& frames,
                                     const std::vector<frontend::StampedPose>& filter_trajectory,
                                     const std::vector<std::size_t>& keyframe_frames, const RelativeEdgeNoise& noise,
                                     std::size_t min_pairs = 20);
// The same from the wheel odometry's and the filter's poses at the keyframes (equal sizes).
double OdometryTranslationNoiseScale(const std::vector<frontend::Pose2>& odometry_at_keyframes,
                                     const std::vector<frontend::Pose2>& filter_at_keyframes,
                                     const RelativeEdgeNoise& noise, std::size_t min_pairs = 20);

}  // namespace contextslam::backend
