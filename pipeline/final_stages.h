#pragma once

// The stages Finish() runs once every frame is in: the final placement of the filter's scans
// on its own map, and for the fused method the full backend solve and the fused map.

#include <vector>

#include <nlohmann/json.hpp>

#include "backend/fusion.h"
#include "backend/pose_graph.h"
#include "frontend/input_error.h"
#include "frontend/sensor_frame.h"
#include "mapping/rbpf.h"
#include "mapping/scan_matcher.h"
#include "pipeline/slam_session.h"

namespace contextslam::pipeline {

// The backend's options as the session runs it: config.backend with the context noise of the
// filter, the robust loss of the configuration and the session's threads.
backend::FusionOptions BackendOptions(const SessionOptions& options);

struct FilterStageResult {
  MapProduct map;
  nlohmann::json report;  // report.json's "filter"
};

// The filter's best particle: its grid, its landmarks, and one pose per frame placed on its final
// map — by the smooth alignment of the fused map (config.smooth_refinement, a bicubic likelihood
// field and Levenberg-Marquardt) or by GMapping's hill climbing (config.refinement) — so that
// with smooth_refinement off the `rbpf` method is GMapping's scan placement throughout.
FilterStageResult PlaceFilterScans(const std::vector<frontend::SensorFrame>& frames, const mapping::Rbpf& filter,
                                   const SessionOptions& options);
// The filter's map and trajectory as it holds them, its scans not placed again (for a session
// that kept no frames).
FilterStageResult UnplacedFilterResult(const mapping::Rbpf& filter, const SessionOptions& options);

struct FusedStageResult {
  MapProduct map;
  backend::PoseGraph graph;  // in the map's frame (moved with it)
  nlohmann::json report;     // report.json's "backend"
};

// The backend over the filter's placed trajectory, then the fused map drawn from its solution.
// An error when the final solve fails or is not usable.
frontend::Result<FusedStageResult> FuseAndRender(const std::vector<frontend::SensorFrame>& frames,
                                                 const MapProduct& filtered, const mapping::ScanMatcher& matcher,
                                                 const SessionOptions& options);

}  // namespace contextslam::pipeline
