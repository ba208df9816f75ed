contextslam_add_test(search_tests
  SOURCES
    aisles_test.cc
    aisles_world_test.cc
    deliberation_test.cc
    frontiers_test.cc
    grid_raster_test.cc
    product_catalog_test.cc
  LIBS contextslam::search opencv_imgproc ${CONTEXTSLAM_YAML_TARGET})

contextslam_add_test(search_planning_tests
  SOURCES
    path_follower_test.cc
    path_planner_test.cc
    travel_distance_test.cc
    traversability_test.cc
  LIBS contextslam::search)
