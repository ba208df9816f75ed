include(GoogleTest)

# contextslam_add_test(name SOURCES a.cc ... LIBS lib ...): one GoogleTest executable.
function(contextslam_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CONTEXTSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CONTEXTSLAM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  contextslam_target_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(frontend)
add_subdirectory(mapping)
add_subdirectory(backend)
add_subdirectory(apps)
add_subdirectory(eval)
add_subdirectory(integration)
