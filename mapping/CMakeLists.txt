add_library(contextslam_mapping STATIC)
add_library(contextslam::mapping ALIAS contextslam_mapping)
target_sources(contextslam_mapping PRIVATE
  dead_reckoning_mapper.cc
  grid_image.cc
  map_picture.cc
  occupancy_grid.cc
  scan_inserter.cc
)
target_link_libraries(contextslam_mapping
  PUBLIC contextslam::frontend Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
contextslam_target_options(contextslam_mapping)
