# console-cost: what aquapool-console costs the nodes, and glass-to-page latency.
add_library(aquapool_bench_console console_cost_bench.cpp)
target_link_libraries(aquapool_bench_console PUBLIC aquapool_bench_harness PRIVATE aquapool_console aquapool_node
                      aquapool_warnings)
