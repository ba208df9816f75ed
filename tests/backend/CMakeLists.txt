contextslam_add_test(backend_tests
  SOURCES
    angle_manifold_test.cc
    context_association_test.cc
    correlative_matcher_test.cc
    cross_check_test.cc
    fusion_test.cc
    g2o_io_test.cc
    graph_optimizer_test.cc
    keyframes_test.cc
    point_in_pose_residual_test.cc
    pose_prior_residual_test.cc
    range_bearing_residual_test.cc
    relative_pose_residual_test.cc
    smooth_scan_refinement_test.cc
    submaps_test.cc
    square_loop_solve_test.cc
  LIBS contextslam::backend)
