# A fuzz target per parser, each with a seed corpus in corpus/<target>/ that also keeps every
# input that once crashed it. With CONTEXTSLAM_FUZZ (clang) they are libFuzzer programs that
# scripts/run-fuzzers.sh runs for a bounded time; in any build each also runs once over its
# corpus as a test.
function(contextslam_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  if(CONTEXTSLAM_FUZZ)
    add_executable(${name} ${name}.cc)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set(replay_args -runs=0)
  else()
    add_executable(${name} ${name}.cc replay_main.cc)
    set(replay_args)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  contextslam_target_options(${name})
  add_test(NAME ${name}_corpus COMMAND ${name} ${replay_args} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
endfunction()

contextslam_add_fuzzer(fuzz_carmen_log LIBS contextslam::frontend)
contextslam_add_fuzzer(fuzz_pgm LIBS contextslam::frontend)
contextslam_add_fuzzer(fuzz_g2o LIBS contextslam::backend)
contextslam_add_fuzzer(fuzz_text_tables LIBS contextslam::eval)
contextslam_add_fuzzer(fuzz_config LIBS contextslam::pipeline)
