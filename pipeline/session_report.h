#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "backend/fusion.h"
#include "backend/online_fusion.h"
#include "frontend/carmen_log.h"
#include "mapping/context_ekf.h"
#include "mapping/rbpf.h"

namespace contextslam::pipeline {

// What reading the log found: counts, skipped types, bad lines, time-order quirks.
nlohmann::json LogReportJson(const frontend::CarmenReadReport& report);

// The filter's history: updates, N_eff per update, resamplings, failed matches, and the time per
// update (mean, median, 95th percentile).
nlohmann::json FilterReportJson(const std::vector<mapping::RbpfUpdateRecord>& updates, int particles);

// The backend's graph, loop closures (with the outliers), solves and the cross-check of the
// filter against the graph.
nlohmann::json BackendReportJson(const backend::FusionResult& fusion, double seconds);

// What the online graph did while frames arrived: keyframes, solves, loop closures, outliers
// removed, edges rebuilt when the best particle changed, and its last cross-check.
nlohmann::json OnlineReportJson(const backend::OnlineFusion& online);

// context.json: each landmark's text, mean, 2×2 covariance and observation count.
nlohmann::json ContextMapJson(const std::vector<mapping::ContextLandmark>& landmarks);

}  // namespace contextslam::pipeline
