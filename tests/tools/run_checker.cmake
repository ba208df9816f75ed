# cmake -DBASH=... -DCHECKER=... -DROOT=... -DEXPECT_EXIT=0|nonzero -P run_checker.cmake
# Runs a checker script on ROOT, prints what it printed, and fails unless its exit code is the
# expected one. A wrong exit code also prints "UNEXPECTED EXIT" (tests match it with
# FAIL_REGULAR_EXPRESSION, since PASS_REGULAR_EXPRESSION alone ignores the exit code).
foreach(var BASH CHECKER ROOT EXPECT_EXIT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_checker.cmake: -D${var}=... is required")
  endif()
endforeach()
execute_process(
  COMMAND "${BASH}" "${CHECKER}" "${ROOT}"
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
message("${out}${err}checker exit code: ${rc}")
if(EXPECT_EXIT STREQUAL "nonzero")
  set(ok FALSE)
  if(rc MATCHES "^[0-9]+$" AND NOT rc EQUAL 0)
    set(ok TRUE)
  endif()
else()
  set(ok FALSE)
  if(rc STREQUAL EXPECT_EXIT)
    set(ok TRUE)
  endif()
endif()
if(NOT ok)
  message(FATAL_ERROR "UNEXPECTED EXIT: expected ${EXPECT_EXIT}, got ${rc}")
endif()
