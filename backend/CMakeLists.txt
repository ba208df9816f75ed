# The pose-graph backend: Ceres on SuiteSparse's CHOLMOD. Ceres is PUBLIC: the residual
# headers in residuals/ expose it.
add_library(contextslam_backend STATIC)
add_library(contextslam::backend ALIAS contextslam_backend)
target_sources(contextslam_backend PRIVATE
  g2o_io.cc
  graph_optimizer.cc
  pose_graph.cc
)
target_link_libraries(contextslam_backend
  PUBLIC contextslam::mapping Ceres::ceres
  PRIVATE contextslam_suitesparse_cholmod)
contextslam_target_options(contextslam_backend)
