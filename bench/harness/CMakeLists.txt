# What every bench shares: child processes, servers under test, network namespaces,
# forked members, the room, statistics, tables and plots.
add_library(aquapool_bench_harness
  bridged_hosts.cpp
  child_process.cpp
  dds_domain.cpp
  forked_members.cpp
  load_average.cpp
  plot.cpp
  remote_host.cpp
  report.cpp
  room.cpp
  server_under_test.cpp
  stats.cpp
  table.cpp
)
target_link_libraries(aquapool_bench_harness PUBLIC aquapool_client nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE aquapool_warnings)
