# ddssync, ddsdepth, multihost: the DDS transport without a server (docs/DDS.md).
add_library(aquapool_bench_dds dds_depth_bench.cpp ddssync_bench.cpp multihost_run.cpp)
target_link_libraries(aquapool_bench_dds PUBLIC aquapool_bench_harness PRIVATE aquapool_node aquapool_warnings)
