contextslam_add_test(frontend_legs_tests
  SOURCES
    cluster_features_test.cc
    leg_detector_test.cc
    scan_clusters_test.cc
  LIBS contextslam::legs)
