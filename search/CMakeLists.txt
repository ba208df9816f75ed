# The search stack on the fused context map: frontiers, aisles, the product function,
# deliberation, planning (OMPL stays private to it) and the robot that ties them together.
add_library(contextslam_search STATIC)
add_library(contextslam::search ALIAS contextslam_search)
target_sources(contextslam_search PRIVATE
  grid_raster.cc
  search_robot.cc
)
target_link_libraries(contextslam_search PUBLIC contextslam::pipeline opencv_core)
contextslam_target_options(contextslam_search)
