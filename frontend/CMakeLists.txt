add_library(contextslam_frontend STATIC)
add_library(contextslam::frontend ALIAS contextslam_frontend)
target_sources(contextslam_frontend PRIVATE
  carmen_line_parser.cc
  carmen_log.cc
  carmen_log_reader.cc
  carmen_log_writer.cc
  fault_guard.cc
  file_io.cc
  log_format.cc
  log_summary.cc
  odometry_jumps.cc
  odometry_repair.cc
  odometry_track.cc
  percent_encoding.cc
  pgm_reader.cc
  png_writer.cc
  ros_bag_messages.cc
  ros_bag_reader.cc
  ros_bag_summary.cc
  ros_bag_topics.cc
  ros_bag_writer.cc
  ros_conversions.cc
  sensor_frame_builder.cc
  sensor_frames.cc
  trajectory_io.cc
)
target_link_libraries(contextslam_frontend
  PUBLIC Eigen3::Eigen
  PRIVATE ZLIB::ZLIB PNG::PNG Threads::Threads contextslam_ros_bag)
contextslam_target_options(contextslam_frontend)
contextslam_add_benchmark(bench_ros_bag bench_ros_bag.cc contextslam::frontend)
add_subdirectory(legs)
add_subdirectory(perception)
