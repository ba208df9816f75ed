# The search stack on the fused context map: frontiers, aisles, the product function,
# deliberation, planning (OMPL stays private to it) and the robot that ties them together.
add_library(contextslam_search STATIC)
add_library(contextslam::search ALIAS contextslam_search)
target_sources(contextslam_search PRIVATE
  aisle_tracker.cc
  aisles.cc
  deliberation.cc
  frontiers.cc
  grid_raster.cc
  product_catalog.cc
  search_robot.cc
)
target_link_libraries(contextslam_search PUBLIC contextslam::pipeline opencv_core
  PRIVATE contextslam::perception opencv_imgproc ${CONTEXTSLAM_YAML_TARGET})
contextslam_target_options(contextslam_search)
