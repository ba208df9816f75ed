# Perception from camera images: text on signs read into context observations (Section 3.2)
# and the AprilTags beside products (Section 3.6.3).
add_library(contextslam_perception STATIC)
add_library(contextslam::perception ALIAS contextslam_perception)
target_sources(contextslam_perception PRIVATE
  camera_model.cc
  context_identifier.cc
  context_log_merge.cc
  frame_folder.cc
  image_io.cc
  tag_detector.cc
  text_preprocessing.cc
  text_reader.cc
  word_dictionary.cc
)
target_link_libraries(contextslam_perception
  PUBLIC contextslam::frontend Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs PkgConfig::CONTEXTSLAM_TESSERACT apriltag::apriltag
          ${CONTEXTSLAM_YAML_TARGET})
contextslam_target_options(contextslam_perception)
