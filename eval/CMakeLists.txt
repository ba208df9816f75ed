# Simulator (worlds, lidar, odometry, people, context and product cameras), metrics, studies.
add_library(contextslam_eval STATIC)
add_library(contextslam::eval ALIAS contextslam_eval)
target_sources(contextslam_eval PRIVATE
  child_process.cc
  closed_loop_world.cc
  context_camera.cc
  leg_dataset.cc
  map_wall_fit.cc
  lidar_simulator.cc
  odometry_noise.cc
  plot_axes.cc
  people.cc
  product_camera.cc
  robot_contact.cc
  route_follower.cc
  search_picture.cc
  search_run.cc
  search_table.cc
  simulator.cc
  statistics.cc
  study_plots.cc
  study_report.cc
  study_results.cc
  study_run.cc
  study_runner.cc
  study_spec.cc
  study_summary.cc
  study_summary_md.cc
  study_trials.cc
  trajectory_metrics.cc
  visibility.cc
  wall_bitmap.cc
  world_loader.cc
  world_population.cc
  world_render.cc
  yaml_reader.cc
  yielding_people.cc
)
target_link_libraries(contextslam_eval
  PUBLIC contextslam::pipeline contextslam::search contextslam::frontend Eigen3::Eigen ${CONTEXTSLAM_YAML_TARGET}
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
contextslam_target_options(contextslam_eval)

# Throughput of the simulator (Google Benchmark).
contextslam_add_benchmark(bench_simulator bench_simulator.cc contextslam::eval)
contextslam_add_benchmark(bench_soak bench_soak.cc contextslam::eval)

# Generated camera images with ground truth (aisle signs, AprilTags), the vision benchmark that
# reads them with frontend/perception, and the tag camera of a search that reads its products
# from images.
add_library(contextslam_eval_vision STATIC)
add_library(contextslam::eval_vision ALIAS contextslam_eval_vision)
target_sources(contextslam_eval_vision PRIVATE
  sign_images.cc
  tag_camera.cc
  tag_images.cc
  vision_benchmark.cc
)
target_link_libraries(contextslam_eval_vision
  PUBLIC contextslam::eval contextslam::perception Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc opencv_freetype apriltag::apriltag apriltag::apriltag-utils)
contextslam_target_options(contextslam_eval_vision)
