# Tests of the repository's scripts (not GoogleTest): scripts/check-include-direction.sh on
# fixture trees and on the real source tree.
find_program(CONTEXTSLAM_BASH bash)
if(NOT CONTEXTSLAM_BASH)
  message(STATUS "bash not found: the scripts/ tests are skipped")
  return()
endif()

set(checker ${PROJECT_SOURCE_DIR}/scripts/check-include-direction.sh)
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set(run_checker ${CMAKE_COMMAND} -DBASH=${CONTEXTSLAM_BASH} -DCHECKER=${checker})

# mapping/bad.h includes backend/: the checker must exit non-zero and name that file and line,
# and must not report the allowed includes of mapping/good.h and backend/x.h.
add_test(NAME include_direction_flags_violation
  COMMAND ${run_checker} -DROOT=${fixtures}/include_violation -DEXPECT_EXIT=nonzero
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_checker.cmake)
set_tests_properties(include_direction_flags_violation PROPERTIES
  PASS_REGULAR_EXPRESSION "mapping/bad\\.h:4: mapping may not include from backend"
  FAIL_REGULAR_EXPRESSION "UNEXPECTED EXIT;good\\.h;x\\.h:")

# Only allowed includes (tests/ exempt, pipeline/ and search/ absent): exit 0.
add_test(NAME include_direction_clean_fixture
  COMMAND ${run_checker} -DROOT=${fixtures}/include_clean -DEXPECT_EXIT=0
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_checker.cmake)

# The real tree keeps the layering.
add_test(NAME include_direction_source_tree
  COMMAND ${run_checker} -DROOT=${PROJECT_SOURCE_DIR} -DEXPECT_EXIT=0
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_checker.cmake)
