# What every bench shares: child processes, servers under test, network namespaces,
# forked members, the room, statistics, the report step (tables, CSV, plots), the
# options every bench shares, and a headless browser with an HTTP client (the
# console's bench and tests).
add_library(aquapool_bench_harness
  bridged_hosts.cpp
  child_process.cpp
  console_process.cpp
  common_options.cpp
  dds_domain.cpp
  forked_members.cpp
  headless_browser.cpp
  http_client.cpp
  load_average.cpp
  plot.cpp
  process_cpu.cpp
  remote_host.cpp
  report.cpp
  room.cpp
  server_under_test.cpp
  stats.cpp
  table.cpp
)
# CLI11 is public: every bench adds its own subcommand (command.hpp).
target_link_libraries(aquapool_bench_harness PUBLIC aquapool_client aquapool_room nlohmann_json::nlohmann_json Threads::Threads
                      CLI11::CLI11 PRIVATE Boost::headers OpenSSL::Crypto aquapool_room_pools aquapool_warnings)
# GCC 12's "potential null pointer dereference" inside Boost 1.74's Asio scheduler (as in server/).
set_source_files_properties(headless_browser.cpp http_client.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

