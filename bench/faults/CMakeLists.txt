# faults, soak, badclients, rejoin, snow-rejoin, journal: what survives network faults, bad clients,
# lost nodes, hours of churn and a restart.
add_library(aquapool_bench_faults
  bad_client_bench.cpp
  bad_clients.cpp
  fault_bench.cpp
  fault_run.cpp
  journal_bench.cpp
  rejoin_bench.cpp
  snow_rejoin_bench.cpp
  soak_bench.cpp
)
target_link_libraries(aquapool_bench_faults PUBLIC aquapool_bench_harness aquapool_relay
                      PRIVATE aquapool_node aquapool_warnings)
