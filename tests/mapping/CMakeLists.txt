contextslam_add_test(mapping_tests
  SOURCES
    dead_reckoning_mapper_test.cc
    grid_image_test.cc
    map_picture_test.cc
    occupancy_grid_test.cc
    scan_inserter_test.cc
  LIBS contextslam::mapping opencv_core opencv_imgcodecs)
