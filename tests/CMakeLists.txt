include(GoogleTest)

# contextslam_add_test(name SOURCES a.cc ... LIBS lib ... [LABELS label]): one GoogleTest
# executable. LABELS go on every test it holds: `slow` marks the end-to-end runs, so that
# `ctest -LE slow` is the fast inner loop. One label only: gtest_discover_tests flattens lists
# in PROPERTIES, so "a;b" would not reach LABELS intact.
# Which executables labelled `slow` are built: "all", or a list of names (the sanitizer build of
# CI runs only some of them, and builds only those).
set(CONTEXTSLAM_SLOW_TESTS "all" CACHE STRING "Slow test executables to build: all, or a list of names")

function(contextslam_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(ARG_LABELS STREQUAL "slow" AND NOT CONTEXTSLAM_SLOW_TESTS STREQUAL "all" AND NOT name IN_LIST CONTEXTSLAM_SLOW_TESTS)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CONTEXTSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CONTEXTSLAM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  contextslam_target_options(${name})
  list(LENGTH ARG_LABELS label_count)
  if(label_count GREATER 1)
    message(FATAL_ERROR "contextslam_add_test(${name}): one label only, got '${ARG_LABELS}'")
  endif()
  if(ARG_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(frontend)
add_subdirectory(mapping)
add_subdirectory(backend)
add_subdirectory(pipeline)
add_subdirectory(search)
add_subdirectory(apps)
add_subdirectory(eval)
add_subdirectory(integration)
add_subdirectory(tools)
add_subdirectory(fuzz)
