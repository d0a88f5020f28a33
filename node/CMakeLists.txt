# What a node publishes about itself, for whoever reads it (the console, `aquapool-ctl
# room status`) without the renderer.
add_library(aquapool_node_status STATIC node_status.cpp sync_mode.cpp)
target_link_libraries(aquapool_node_status PUBLIC aquapool_protocol PRIVATE aquapool_warnings)

add_library(aquapool_node
  barrier_scheduler.cpp checkpoint_keeper.cpp duration_window.cpp frame_scheduler.cpp frame_tap.cpp free_scheduler.cpp
  head_tracking.cpp grid_keeper.cpp locked_grid.cpp locked_scheduler.cpp render_node.cpp status_publisher.cpp)
target_link_libraries(aquapool_node PUBLIC aquapool_client aquapool_node_status aquapool_render aquapool_tracking
                      PRIVATE spdlog::spdlog rt aquapool_warnings)

add_executable(aquapool-node main.cpp)
target_link_libraries(aquapool-node PRIVATE aquapool_node CLI11::CLI11 spdlog::spdlog aquapool_warnings)
set_target_properties(aquapool-node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
