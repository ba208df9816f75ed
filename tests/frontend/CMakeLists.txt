contextslam_add_test(frontend_tests
  SOURCES
    carmen_line_parser_test.cc
    carmen_log_reader_test.cc
    carmen_log_writer_test.cc
    fault_guard_test.cc
    file_io_test.cc
    odometry_repair_test.cc
    percent_encoding_test.cc
    pose2_test.cc
    sensor_frames_test.cc
    trajectory_io_test.cc
  LIBS contextslam::frontend ZLIB::ZLIB)

# ROS 1 bags written by the tests with the rosbag library, read back and written.
contextslam_add_test(frontend_bag_tests
  SOURCES
    odometry_track_test.cc
    ros_bag_reader_test.cc
    ros_bag_writer_test.cc
    ros_conversions_test.cc
  LIBS contextslam::frontend contextslam_ros_bag)

# Reads the whole real CARMEN logs of ../shared/data/carmen/ (skips without them): `slow`.
contextslam_add_test(frontend_real_logs_tests
  SOURCES real_carmen_logs_test.cc
  LIBS contextslam::frontend ZLIB::ZLIB
  LABELS slow)

# Reads the real ROS 1 bags of ../shared/data/bags/ against their CARMEN logs (skips without
# them): `slow`.
contextslam_add_test(frontend_real_bags_tests
  SOURCES real_ros_bags_test.cc
  LIBS contextslam::frontend
  LABELS slow)

add_subdirectory(legs)
add_subdirectory(perception)
