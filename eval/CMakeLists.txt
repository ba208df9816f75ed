# Simulator (worlds, lidar, odometry, people, context and product cameras), metrics, studies.
add_library(contextslam_eval STATIC)
add_library(contextslam::eval ALIAS contextslam_eval)
target_sources(contextslam_eval PRIVATE
  context_camera.cc
  lidar_simulator.cc
  odometry_noise.cc
  people.cc
  product_camera.cc
  route_follower.cc
  simulator.cc
  trajectory_metrics.cc
  visibility.cc
  wall_bitmap.cc
  world_loader.cc
  world_population.cc
  world_render.cc
)
target_link_libraries(contextslam_eval
  PUBLIC contextslam::frontend Eigen3::Eigen
  PRIVATE ${CONTEXTSLAM_YAML_TARGET} opencv_core opencv_imgproc)
contextslam_target_options(contextslam_eval)

# Throughput of the simulator (Google Benchmark).
contextslam_add_benchmark(bench_simulator bench_simulator.cc contextslam::eval)
