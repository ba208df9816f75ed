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
  path_follower.cc
  path_planner.cc
  product_catalog.cc
  scan_corridor.cc
  search_robot.cc
  search_robot_aisle_search.cc
  travel_distance.cc
  traversability.cc
)
target_link_libraries(contextslam_search PUBLIC contextslam::pipeline opencv_core
  PRIVATE contextslam::perception opencv_imgproc ${CONTEXTSLAM_YAML_TARGET} ${CONTEXTSLAM_OMPL_LIBRARY})
# OMPL 1.5 exports include directories, not a target; as system headers, its warnings are not ours.
target_include_directories(contextslam_search SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
contextslam_target_options(contextslam_search)

# Planning time on a store-sized map (Google Benchmark).
contextslam_add_benchmark(bench_path_planner bench_path_planner.cc contextslam::search)
