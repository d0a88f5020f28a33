add_library(aquapool_bench
  bad_client_bench.cpp
  bad_clients.cpp
  child_process.cpp
  clock_bench.cpp
  cluster_run.cpp
  coherence_bench.cpp
  coherence_run.cpp
  ddssync_bench.cpp
  droplet_bench.cpp
  fault_bench.cpp
  fault_run.cpp
  fanout_bench.cpp
  ibl_bench.cpp
  journal_bench.cpp
  lit_frame_bench.cpp
  netns.cpp
  pingpong.cpp
  pixel_classifier.cpp
  rejoin_bench.cpp
  plot.cpp
  room.cpp
  server_under_test.cpp
  snow_bench.cpp
  soak_bench.cpp
  stats.cpp
  table.cpp
  tracking_bench.cpp
)
target_link_libraries(aquapool_bench PUBLIC aquapool_client aquapool_node aquapool_render aquapool_tracking aquapool_relay Threads::Threads
                      PRIVATE aquapool_warnings)
target_compile_definitions(aquapool_bench PRIVATE AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")

add_executable(aquapool-bench main.cpp)
target_link_libraries(aquapool-bench PRIVATE aquapool_bench CLI11::CLI11 aquapool_warnings)
target_compile_definitions(aquapool-bench PRIVATE AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")

add_executable(aquapool-animator animator_main.cpp)
target_link_libraries(aquapool-animator PRIVATE aquapool_client CLI11::CLI11 spdlog::spdlog aquapool_warnings)

set_target_properties(aquapool-bench aquapool-animator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The bench starts these from its own directory.
add_dependencies(aquapool-bench aquapoold aquapool-animator aquapool-node aquapool-tracker aquapool-relay)
