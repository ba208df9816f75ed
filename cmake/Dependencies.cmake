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
