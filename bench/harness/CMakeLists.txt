# What every bench shares: child processes, servers under test, network namespaces,
# forked members, the room, statistics, the report step (tables, CSV, plots), the
# options every bench shares.
add_library(aquapool_bench_harness
  bridged_hosts.cpp
  child_process.cpp
  common_options.cpp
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
# CLI11 is public: every bench adds its own subcommand (command.hpp).
target_link_libraries(aquapool_bench_harness PUBLIC aquapool_client aquapool_room nlohmann_json::nlohmann_json Threads::Threads
                      CLI11::CLI11 PRIVATE aquapool_warnings)

