contextslam_add_test(search_tests
  SOURCES
    grid_raster_test.cc
  LIBS contextslam::search)

contextslam_add_test(search_planning_tests
  SOURCES
    path_follower_test.cc
    path_planner_test.cc
    travel_distance_test.cc
    traversability_test.cc
  LIBS contextslam::search)
