# Shared compile settings for every contextslam target.

# Release keeps assertions on: broken invariants must stop the program, not corrupt a map.
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")

function(contextslam_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  if(CONTEXTSLAM_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
    # Under AddressSanitizer Eigen switches to its own aligned allocator, which cannot free the
    # matrices that the (unsanitized) Ceres library allocated with malloc; glibc's malloc is
    # 16-byte aligned on x86-64, so tell Eigen to use it as the libraries do.
    target_compile_definitions(${target} PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
  if(CONTEXTSLAM_FUZZ)
    # Coverage for libFuzzer in every library; only the fuzz targets link its main.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# contextslam_add_benchmark(name source lib ...): a Google Benchmark executable, built only when
# the library is installed and the build is not sanitized (timings under the sanitizers mean
# nothing); CONTEXTSLAM_SOURCE_DIR lets it find the bundled data.
function(contextslam_add_benchmark name source)
  if(NOT CONTEXTSLAM_HAVE_BENCHMARK OR CONTEXTSLAM_SANITIZE)
    return()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE CONTEXTSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  contextslam_target_options(${name})
endfunction()
