# Runs the contextslam program end to end (map, optimize, eval, bench, study): `slow`.
contextslam_add_test(apps_e2e_tests
  SOURCES
    bench_command_test.cc
    convert_command_test.cc
    eval_command_test.cc
    legs_command_test.cc
    map_command_test.cc
    optimize_command_test.cc
    search_command_test.cc
    simulate_command_test.cc
    study_command_test.cc
  LIBS contextslam::cli nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs
  LABELS slow)
if(TARGET apps_e2e_tests)  # not built when CONTEXTSLAM_SLOW_TESTS leaves it out
  target_compile_definitions(apps_e2e_tests PRIVATE CONTEXTSLAM_BINARY="$<TARGET_FILE:contextslam>")
  add_dependencies(apps_e2e_tests contextslam)
endif()

# The camera commands (ocr, ocr --frames into map, tags) end to end, on generated images:
# `slow`, as the program runs; the library code they use runs under the sanitizers in
# perception_tests.
contextslam_add_test(apps_vision_tests
  SOURCES ocr_command_test.cc tags_command_test.cc
  LIBS contextslam::eval_vision contextslam::frontend nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs
  LABELS slow)
if(TARGET apps_vision_tests)  # not built when CONTEXTSLAM_SLOW_TESTS leaves it out
  target_compile_definitions(apps_vision_tests PRIVATE CONTEXTSLAM_BINARY="$<TARGET_FILE:contextslam>")
  add_dependencies(apps_vision_tests contextslam)
endif()
