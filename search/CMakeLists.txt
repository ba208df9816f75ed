# The search stack on the fused map; OMPL stays private to it.
add_library(contextslam_search INTERFACE)
add_library(contextslam::search ALIAS contextslam_search)
target_link_libraries(contextslam_search INTERFACE contextslam::pipeline)
