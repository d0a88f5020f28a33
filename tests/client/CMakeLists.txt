add_executable(client_test
  client_handshake_test.cpp
  client_test.cpp
  clock_sync_test.cpp
  ready_gate_test.cpp
  replica_test.cpp
  request_table_test.cpp
  resync_test.cpp
  transport_cli_test.cpp
)
target_link_libraries(client_test PRIVATE aquapool_client CLI11::CLI11 GTest::gtest_main aquapool_warnings)
gtest_discover_tests(client_test PROPERTIES LABELS "unit")
