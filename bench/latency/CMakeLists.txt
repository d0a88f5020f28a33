# fanout, clock, tracking: how long a commit, a clock estimate and a head pose take to arrive.
add_library(aquapool_bench_latency clock_bench.cpp fanout_bench.cpp pingpong.cpp tracking_bench.cpp
            wake_floor.cpp)
target_link_libraries(aquapool_bench_latency PUBLIC aquapool_bench_harness
                      PRIVATE aquapool_node aquapool_tracking aquapool_warnings)
