# Every dependency is found once here. A missing one stops the configure step with the
# Debian package that provides it (scripts/install-deps.sh installs them all).

macro(contextslam_require name debian_package)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR
      "contextslam needs ${name}: install the Debian package '${debian_package}' "
      "(apt-get install ${debian_package}, or run scripts/install-deps.sh).")
  endif()
endmacro()

# The core five.
contextslam_require(Eigen3 libeigen3-dev NO_MODULE)
contextslam_require(Ceres libceres-dev)
contextslam_require(OpenCV libopencv-dev COMPONENTS core imgproc imgcodecs)
contextslam_require(ompl libompl-dev)

# SuiteSparse 5 on Debian 12 ships no CMake config: find CHOLMOD, the part Ceres' sparse
# Cholesky runs on, directly.
find_path(CONTEXTSLAM_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CONTEXTSLAM_CHOLMOD_LIBRARY NAMES cholmod)
if(NOT CONTEXTSLAM_CHOLMOD_INCLUDE_DIR OR NOT CONTEXTSLAM_CHOLMOD_LIBRARY)
  message(FATAL_ERROR "contextslam needs SuiteSparse (CHOLMOD): install the Debian package 'libsuitesparse-dev'.")
endif()
add_library(contextslam_suitesparse_cholmod INTERFACE IMPORTED)
target_include_directories(contextslam_suitesparse_cholmod INTERFACE ${CONTEXTSLAM_CHOLMOD_INCLUDE_DIR})
target_link_libraries(contextslam_suitesparse_cholmod INTERFACE ${CONTEXTSLAM_CHOLMOD_LIBRARY})

# Libraries that serve the core.
contextslam_require(ZLIB zlib1g-dev)
contextslam_require(PNG libpng-dev)
contextslam_require(yaml-cpp libyaml-cpp-dev)
contextslam_require(nlohmann_json nlohmann-json3-dev)
contextslam_require(CLI11 libcli11-dev)
contextslam_require(TBB libtbb-dev)
contextslam_require(Threads libc6-dev)

# OMPL 1.5 exports variables, not a target; its OMPL_LIBRARIES also drags in Boost and ODE.
find_library(CONTEXTSLAM_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS})
if(NOT CONTEXTSLAM_OMPL_LIBRARY)
  message(FATAL_ERROR "contextslam needs the OMPL library: install the Debian package 'libompl-dev'.")
endif()

# yaml-cpp 0.7 on Debian 12 names its target 'yaml-cpp' without a namespace.
if(TARGET yaml-cpp::yaml-cpp)
  set(CONTEXTSLAM_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(CONTEXTSLAM_YAML_TARGET yaml-cpp)
endif()

# Perception from camera images: Tesseract OCR (with Leptonica, its image library) through
# pkg-config, as Debian ships no CMake configuration for it; AprilTag's own configuration;
# OpenCV's freetype module renders test signs with the fonts of Debian's font packages.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CONTEXTSLAM_TESSERACT QUIET IMPORTED_TARGET tesseract lept)
endif()
if(NOT CONTEXTSLAM_TESSERACT_FOUND)
  message(FATAL_ERROR "contextslam needs Tesseract and Leptonica: install the Debian packages "
                      "'libtesseract-dev' 'libleptonica-dev' 'tesseract-ocr-eng' and 'pkg-config'.")
endif()
contextslam_require(apriltag libapriltag-dev CONFIG)
if(NOT TARGET opencv_freetype)
  message(FATAL_ERROR "contextslam needs OpenCV's freetype module: install the Debian package 'libopencv-contrib-dev'.")
endif()

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  contextslam_require(GTest googletest)
endif()

# Google Benchmark is optional: without it the benchmark executables are not built.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  set(CONTEXTSLAM_HAVE_BENCHMARK ON)
else()
  set(CONTEXTSLAM_HAVE_BENCHMARK OFF)
  message(STATUS "Google Benchmark not found (Debian package 'libbenchmark-dev'): benchmarks are not built.")
endif()

# ROS 1 bag storage and message headers (Debian's librosbag-storage-dev and the *-msgs-dev
# packages). Their own CMake configurations need catkin and ament, so the headers and libraries
# are found directly. Five dependencies keep their headers one folder deeper, in a folder of
# their own name.
find_path(CONTEXTSLAM_ROSBAG_INCLUDE_DIR rosbag/bag.h)
find_path(CONTEXTSLAM_ROS_MSGS_INCLUDE_DIR sensor_msgs/LaserScan.h)
set(contextslam_ros_libraries rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
set(contextslam_ros_library_paths)
foreach(library ${contextslam_ros_libraries})
  find_library(CONTEXTSLAM_ROS_${library}_LIBRARY NAMES ${library})
  if(NOT CONTEXTSLAM_ROS_${library}_LIBRARY)
    message(FATAL_ERROR "contextslam needs lib${library}: install the Debian packages 'librosbag-storage-dev' "
                        "'libsensor-msgs-dev' 'libnav-msgs-dev' 'libtf2-msgs-dev' 'libstd-msgs-dev'.")
  endif()
  list(APPEND contextslam_ros_library_paths ${CONTEXTSLAM_ROS_${library}_LIBRARY})
endforeach()
if(NOT CONTEXTSLAM_ROSBAG_INCLUDE_DIR OR NOT CONTEXTSLAM_ROS_MSGS_INCLUDE_DIR)
  message(FATAL_ERROR "contextslam needs the ROS bag and message headers: install the Debian packages "
                      "'librosbag-storage-dev' 'libsensor-msgs-dev' 'libnav-msgs-dev' 'libtf2-msgs-dev' 'libstd-msgs-dev'.")
endif()
set(contextslam_ros_include_dirs ${CONTEXTSLAM_ROSBAG_INCLUDE_DIR})
foreach(nested pluginlib class_loader rcpputils rcutils ament_index_cpp)
  if(EXISTS ${CONTEXTSLAM_ROSBAG_INCLUDE_DIR}/${nested}/${nested})
    list(APPEND contextslam_ros_include_dirs ${CONTEXTSLAM_ROSBAG_INCLUDE_DIR}/${nested})
  endif()
endforeach()
add_library(contextslam_ros_bag INTERFACE IMPORTED)
# As system headers: their warnings are not ours.
target_include_directories(contextslam_ros_bag SYSTEM INTERFACE ${contextslam_ros_include_dirs})
target_link_libraries(contextslam_ros_bag INTERFACE ${contextslam_ros_library_paths})
