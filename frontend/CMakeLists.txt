add_library(contextslam_frontend STATIC)
add_library(contextslam::frontend ALIAS contextslam_frontend)
target_sources(contextslam_frontend PRIVATE
  carmen_line_parser.cc
  carmen_log.cc
  carmen_log_reader.cc
  carmen_log_writer.cc
  file_io.cc
  odometry_repair.cc
  percent_encoding.cc
  pgm_reader.cc
  png_writer.cc
  sensor_frames.cc
  trajectory_io.cc
)
target_link_libraries(contextslam_frontend
  PUBLIC Eigen3::Eigen
  PRIVATE ZLIB::ZLIB PNG::PNG)
contextslam_target_options(contextslam_frontend)
