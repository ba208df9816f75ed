# The pose-graph backend: Ceres on SuiteSparse's CHOLMOD.
add_library(contextslam_backend INTERFACE)
add_library(contextslam::backend ALIAS contextslam_backend)
target_link_libraries(contextslam_backend INTERFACE
  contextslam::mapping Ceres::ceres contextslam_suitesparse_cholmod)
