# room: a room's lifecycle through the agents, across namespace hosts (docs/BENCH.md).
add_library(aquapool_bench_room room_bench.cpp)
target_link_libraries(aquapool_bench_room PUBLIC aquapool_bench_harness PRIVATE aquapool_room_control aquapool_warnings)
