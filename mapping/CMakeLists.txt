add_library(contextslam_mapping STATIC)
add_library(contextslam::mapping ALIAS contextslam_mapping)
target_sources(contextslam_mapping PRIVATE
  context_ekf.cc
  context_map.cc
  dead_reckoning_mapper.cc
  gaussian_proposal.cc
  grid_image.cc
  hit_cells.cc
  map_picture.cc
  motion_model.cc
  occupancy_grid.cc
  rbpf.cc
  resampling.cc
  scan_inserter.cc
  scan_degeneracy.cc
  scan_matcher.cc
  scan_refinement.cc
)
target_link_libraries(contextslam_mapping
  PUBLIC contextslam::frontend Eigen3::Eigen
  PRIVATE TBB::tbb opencv_core opencv_imgproc)
contextslam_target_options(contextslam_mapping)

# Throughput of the scan matcher on real data (Google Benchmark).
contextslam_add_benchmark(bench_scan_matcher bench_scan_matcher.cc contextslam::mapping)
