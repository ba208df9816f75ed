contextslam_add_test(apps_tests
  SOURCES
    bench_command_test.cc
    eval_command_test.cc
    map_command_test.cc
    map_config_test.cc
    optimize_command_test.cc
  LIBS contextslam::cli nlohmann_json::nlohmann_json)
target_compile_definitions(apps_tests PRIVATE CONTEXTSLAM_BINARY="$<TARGET_FILE:contextslam>")
add_dependencies(apps_tests contextslam)
