# Simulator, metrics, statistics, studies and plots.
add_library(contextslam_eval INTERFACE)
add_library(contextslam::eval ALIAS contextslam_eval)
target_link_libraries(contextslam_eval INTERFACE contextslam::search)
