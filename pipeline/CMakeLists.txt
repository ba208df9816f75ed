# The SLAM pipeline as a library: the session every mapping command runs, its configuration
# (YAML) and its report (JSON).
add_library(contextslam_pipeline STATIC)
add_library(contextslam::pipeline ALIAS contextslam_pipeline)
target_sources(contextslam_pipeline PRIVATE
  final_stages.cc
  log_frames.cc
  method.cc
  run_limits.cc
  session_report.cc
  slam_config.cc
  slam_session.cc
)
target_link_libraries(contextslam_pipeline
  PUBLIC contextslam::backend contextslam::legs nlohmann_json::nlohmann_json
  PRIVATE ${CONTEXTSLAM_YAML_TARGET})
contextslam_target_options(contextslam_pipeline)
