# compare: aquapool against Redis pub/sub and ZeroMQ (docs/COMPARE.md), and the peer
# process it starts.
add_library(aquapool_bench_compare
  aquapool_link.cpp
  compare_bench.cpp
  link.cpp
  payload.cpp
  render.cpp
  results.cpp
  run.cpp
  sampler.cpp
)
target_link_libraries(aquapool_bench_compare PUBLIC aquapool_bench_harness
                      PRIVATE aquapool_bench_coherence aquapool_warnings)

# The baselines, each only where its library was found.
if(CycloneDDS_FOUND)
  target_compile_definitions(aquapool_bench_compare PRIVATE AQUAPOOL_BENCH_WITH_DDS=1)
endif()
if(HIREDIS_FOUND)
  target_sources(aquapool_bench_compare PRIVATE baselines/free_port.cpp baselines/redis_link.cpp)
  target_link_libraries(aquapool_bench_compare PRIVATE PkgConfig::HIREDIS)
  target_compile_definitions(aquapool_bench_compare PRIVATE AQUAPOOL_BENCH_WITH_REDIS=1)
endif()
if(LIBZMQ_FOUND)
  target_sources(aquapool_bench_compare PRIVATE baselines/zmq_link.cpp)
  target_link_libraries(aquapool_bench_compare PRIVATE PkgConfig::LIBZMQ)
  target_compile_definitions(aquapool_bench_compare PRIVATE AQUAPOOL_BENCH_WITH_ZMQ=1)
endif()

add_executable(aquapool-compare-peer peer_main.cpp)
target_link_libraries(aquapool-compare-peer PRIVATE aquapool_bench_compare CLI11::CLI11 aquapool_warnings)
set_target_properties(aquapool-compare-peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
