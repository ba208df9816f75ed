contextslam_add_test(search_tests
  SOURCES
    grid_raster_test.cc
  LIBS contextslam::search)
