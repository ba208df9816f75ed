contextslam_add_test(pipeline_tests
  SOURCES
    leg_filter_test.cc
    run_limits_test.cc
    slam_config_test.cc
  LIBS contextslam::pipeline)

# Whole runs of the session on the bundled sample: `slow`.
contextslam_add_test(pipeline_session_tests
  SOURCES
    slam_session_test.cc
  LIBS contextslam::pipeline
  LABELS slow)
