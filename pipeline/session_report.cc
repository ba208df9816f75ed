#include "pipeline/session_report.h"

#include <algorithm>

namespace contextslam::pipeline {
namespace {

// The q-quantile (0..1) of 'values' by the nearest-rank method.
double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

}  // namespace

nlohmann::json LogReportJson(const frontend::CarmenReadReport& r) {
  nlohmann::json bad = nlohmann::json::array();
  for (const auto& b : r.bad_lines) bad.push_back({{"line", b.line}, {"reason", b.reason}});
  return {{"lines", r.lines},
          {"comment_lines", r.comment_lines},
          {"blank_lines", r.blank_lines},
          {"messages", r.message_counts},
          {"skipped_message_types", r.skipped_types},
          {"bad_line_count", r.bad_lines.size()},
          {"bad_lines", bad},
          {"backward_jumps", r.backward_jumps},
          {"max_backward_jump_s", r.max_backward_jump_s},
          {"reordered_messages", r.reordered_messages}};
}

nlohmann::json FilterReportJson(const std::vector<mapping::RbpfUpdateRecord>& updates, int particles) {
  std::vector<double> seconds, neff;
  std::vector<std::size_t> resampled_at;
  int failed = 0;
  for (const auto& u : updates) {
    seconds.push_back(u.seconds);
    neff.push_back(u.effective_sample_size);
    if (u.resampled) resampled_at.push_back(u.frame_index);
    failed += u.failed_matches;
  }
  double total = 0.0;
  for (const double s : seconds) total += s;
  return {{"particles", particles},
          {"updates", updates.size()},
          {"resamplings", resampled_at.size()},
          {"resampled_at_frames", resampled_at},
          {"failed_matches", failed},
          {"effective_sample_size", neff},
          {"update_time_s",
           {{"total", total},
            {"mean", updates.empty() ? 0.0 : total / static_cast<double>(updates.size())},
            {"median", Quantile(seconds, 0.5)},
            {"p95", Quantile(seconds, 0.95)}}}};
}

namespace {

nlohmann::json CrossCheckJson(const backend::CrossCheck& check) {
  return {{"mean_translation_m", check.mean_translation_m},
          {"max_translation_m", check.max_translation_m},
          {"mean_rotation_rad", check.mean_rotation_rad},
          {"max_rotation_rad", check.max_rotation_rad},
          {"disagreeing_keyframes", check.disagreeing_keyframes},
          {"verdict", backend::CrossCheckVerdictName(check.verdict)}};
}

}  // namespace

nlohmann::json BackendReportJson(const backend::FusionResult& fusion, double seconds) {
  nlohmann::json closures = nlohmann::json::array();
  std::size_t scan = 0, context = 0, outliers = 0;
  for (const backend::LoopClosure& c : fusion.closures) {
    (c.kind == backend::LoopClosureKind::kScan ? scan : context) += 1;
    outliers += c.outlier ? 1 : 0;
    nlohmann::json entry = {{"kind", backend::LoopClosureKindName(c.kind)},
                            {"from", c.from_id},
                            {"to", c.to_id},
                            {"score", c.score},
                            {"chi2", c.chi2},
                            {"outlier", c.outlier}};
    if (c.kind == backend::LoopClosureKind::kContext) entry["text"] = c.text;
    closures.push_back(entry);
  }
  const backend::CrossCheck& check = fusion.cross_check;
  return {
      {"keyframes", fusion.graph.poses.size()},
      {"landmarks", fusion.graph.landmarks.size()},
      {"pose_edges", fusion.graph.pose_edges.size()},
      {"landmark_edges", fusion.graph.landmark_edges.size()},
      {"scan_closure_attempts", fusion.scan_closure_attempts},
      {"scan_closures", scan},
      {"context_loop_closures", context},
      {"outliers", outliers},
      {"closures", closures},
      {"resolves", fusion.resolves},
      {"odometry_noise_scale", fusion.odometry_noise_scale},
      {"final_solve",
       {{"iterations", fusion.final_solve.iterations},
        {"initial_cost", fusion.final_solve.initial_cost},
        {"final_cost", fusion.final_solve.final_cost},
        {"seconds", fusion.final_solve.time_s}}},
      {"cross_check", CrossCheckJson(check)},
      {"seconds",
       {{"submaps", fusion.submaps_s},
        {"graph", fusion.graph_s},
        {"final_solve", fusion.final_solve_s},
        {"total", seconds}}},
  };
}

nlohmann::json OnlineReportJson(const backend::OnlineFusion& online) {
  return {{"keyframes", online.keyframe_frames().size()},
          {"landmarks", online.graph().landmarks.size()},
          {"solves", online.solves()},
          {"loop_closures", online.loop_closures()},
          {"removed_outliers", online.removed_outliers()},
          {"rebuilt_filter_edges", online.rebuilt_edges()},
          {"cross_check", CrossCheckJson(online.cross_check())}};
}

nlohmann::json ContextMapJson(const std::vector<mapping::ContextLandmark>& landmarks) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& l : landmarks) {
    list.push_back(
        {{"text", l.text},
         {"mean", {l.mean_m.x(), l.mean_m.y()}},
         {"covariance", {{l.covariance(0, 0), l.covariance(0, 1)}, {l.covariance(1, 0), l.covariance(1, 1)}}},
         {"observations", l.observations},
         {"aisle", nullptr}});
  }
  return {{"frame", "map"}, {"landmarks", list}, {"aisles", nlohmann::json::array()}};
}

}  // namespace contextslam::pipeline
