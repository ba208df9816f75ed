# The pose-graph backend: Ceres on SuiteSparse's CHOLMOD. Ceres is PUBLIC: the residual
# headers in residuals/ expose it.
add_library(contextslam_backend STATIC)
add_library(contextslam::backend ALIAS contextslam_backend)
target_sources(contextslam_backend PRIVATE
  branch_and_bound_matcher.cc
  context_association.cc
  correlative_matcher.cc
  cross_check.cc
  edge_models.cc
  fusion.cc
  fusion_options.cc
  g2o_io.cc
  graph_optimizer.cc
  graph_solver.cc
  graph_travel.cc
  keyframes.cc
  likelihood_field.cc
  loop_closures.cc
  map_consistency.cc
  odometry_calibration.cc
  online_fusion.cc
  pose_graph.cc
  scan_closure_search.cc
  scan_loop_closure.cc
  smooth_scan_refinement.cc
  submaps.cc
  fused_map.cc
)
target_link_libraries(contextslam_backend
  PUBLIC contextslam::mapping Ceres::ceres
  PRIVATE contextslam_suitesparse_cholmod opencv_core opencv_imgproc TBB::tbb)
contextslam_target_options(contextslam_backend)
