add_library(aquapool_bench
  bad_client_bench.cpp
  bad_clients.cpp
  bridged_hosts.cpp
  child_process.cpp
  clock_bench.cpp
  cluster_run.cpp
  coherence_bench.cpp
  coherence_run.cpp
  compare_aquapool_link.cpp
  compare_bench.cpp
  compare_link.cpp
  compare_payload.cpp
  compare_render.cpp
  compare_results.cpp
  compare_run.cpp
  compare_sampler.cpp
  dds_bench_domain.cpp
  dds_depth_bench.cpp
  ddssync_bench.cpp
  droplet_bench.cpp
  fault_bench.cpp
  fault_run.cpp
  forked_members.cpp
  grab_instants.cpp
  fanout_bench.cpp
  ibl_bench.cpp
  journal_bench.cpp
  lit_frame_bench.cpp
  load_average.cpp
  multihost_run.cpp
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

# aquapool-bench compare's baselines (docs/COMPARE.md), each only where its library was found.
if(CycloneDDS_FOUND)
  target_compile_definitions(aquapool_bench PRIVATE AQUAPOOL_BENCH_WITH_DDS=1)
endif()
if(HIREDIS_FOUND)
  target_sources(aquapool_bench PRIVATE baselines/free_port.cpp baselines/redis_link.cpp)
  target_link_libraries(aquapool_bench PRIVATE PkgConfig::HIREDIS)
  target_compile_definitions(aquapool_bench PRIVATE AQUAPOOL_BENCH_WITH_REDIS=1)
endif()
if(LIBZMQ_FOUND)
  target_sources(aquapool_bench PRIVATE baselines/zmq_link.cpp)
  target_link_libraries(aquapool_bench PRIVATE PkgConfig::LIBZMQ)
  target_compile_definitions(aquapool_bench PRIVATE AQUAPOOL_BENCH_WITH_ZMQ=1)
endif()
add_executable(aquapool-compare-peer compare_peer_main.cpp)
target_link_libraries(aquapool-compare-peer PRIVATE aquapool_bench CLI11::CLI11 aquapool_warnings)

add_executable(aquapool-bench main.cpp)
target_link_libraries(aquapool-bench PRIVATE aquapool_bench CLI11::CLI11 aquapool_warnings)
target_compile_definitions(aquapool-bench PRIVATE AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")

add_executable(aquapool-animator animator_main.cpp)
target_link_libraries(aquapool-animator PRIVATE aquapool_client CLI11::CLI11 spdlog::spdlog aquapool_warnings)

set_target_properties(aquapool-bench aquapool-animator aquapool-compare-peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The bench starts these from its own directory.
add_dependencies(aquapool-bench aquapoold aquapool-animator aquapool-node aquapool-tracker aquapool-relay)
add_dependencies(aquapool-bench aquapool-compare-peer)
