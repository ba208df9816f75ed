# Leg detection in laser scans (Section 3.3): clusters, features, a random forest, static weights.
find_package(OpenCV REQUIRED COMPONENTS core ml)
add_library(contextslam_legs STATIC)
add_library(contextslam::legs ALIAS contextslam_legs)
target_sources(contextslam_legs PRIVATE
  cluster_features.cc
  default_model.cc
  leg_classifier.cc
  leg_detector.cc
  scan_clusters.cc
)
# The shipped model's place in the source tree, the last resort of DefaultLegModelPath().
target_compile_definitions(contextslam_legs PRIVATE
  CONTEXTSLAM_SOURCE_LEG_MODEL="${PROJECT_SOURCE_DIR}/data/models/legs.yml")
target_link_libraries(contextslam_legs
  PUBLIC contextslam::frontend Eigen3::Eigen
  PRIVATE opencv_core opencv_ml)
contextslam_target_options(contextslam_legs)
