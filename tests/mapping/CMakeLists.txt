contextslam_add_test(mapping_tests
  SOURCES
    context_ekf_test.cc
    context_map_test.cc
    dead_reckoning_mapper_test.cc
    gaussian_proposal_test.cc
    grid_image_test.cc
    hit_cells_test.cc
    map_picture_test.cc
    motion_model_test.cc
    non_positive_exp_test.cc
    occupancy_grid_test.cc
    resampling_test.cc
    scan_degeneracy_test.cc
    scan_matcher_test.cc
    scan_refinement_test.cc
    scan_inserter_test.cc
  LIBS contextslam::mapping TBB::tbb opencv_core opencv_imgcodecs)
