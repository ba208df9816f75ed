contextslam_add_test(pipeline_tests
  SOURCES
    slam_config_test.cc
  LIBS contextslam::pipeline)
