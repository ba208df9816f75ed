# The command-line program. Its commands live in a library so that tests can run them.
add_library(contextslam_cli STATIC)
add_library(contextslam::cli ALIAS contextslam_cli)
target_sources(contextslam_cli PRIVATE
  bench_command.cc
  bench_vision_command.cc
  convert_command.cc
  eval_command.cc
  info_command.cc
  legs_command.cc
  map_command.cc
  ocr_command.cc
  online_bench.cc
  optimize_command.cc
  progress_bar.cc
  search_command.cc
  search_table_command.cc
  simulate_command.cc
  study_command.cc
  train_legs_command.cc
  tags_command.cc
)
target_link_libraries(contextslam_cli
  PUBLIC contextslam::pipeline contextslam::eval CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE ${CONTEXTSLAM_YAML_TARGET} opencv_core opencv_imgproc)
contextslam_target_options(contextslam_cli)
# Camera commands (ocr, tags, bench-vision) and the dictionary they use by default.
target_link_libraries(contextslam_cli PRIVATE contextslam::perception contextslam::eval_vision opencv_imgcodecs)
target_compile_definitions(contextslam_cli PRIVATE
  CONTEXTSLAM_DEFAULT_DICTIONARY="${PROJECT_SOURCE_DIR}/data/dictionary/store-words.txt")

add_executable(contextslam main.cc)
target_link_libraries(contextslam PRIVATE contextslam::cli)
contextslam_target_options(contextslam)
