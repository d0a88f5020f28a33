add_executable(client_test
  client_handshake_test.cpp
  client_test.cpp
  clock_sync_test.cpp
  data_files_test.cpp
  direct_calls_test.cpp
  event_loop_test.cpp
  ready_gate_test.cpp
  replica_test.cpp
  request_table_test.cpp
  resync_test.cpp
  transport_cli_test.cpp
)
target_link_libraries(client_test PRIVATE aquapool_client CLI11::CLI11 GTest::gtest_main aquapool_warnings)
gtest_discover_tests(client_test PROPERTIES LABELS "unit")

# The TCP transport's errors against a stand-in server on 127.0.0.1.
add_executable(client_tcp_integration_test tcp_transport_integration_test.cpp)
target_link_libraries(client_tcp_integration_test
  PRIVATE aquapool_client Boost::headers GTest::gtest_main aquapool_warnings)
gtest_discover_tests(client_tcp_integration_test PROPERTIES LABELS "integration" TIMEOUT 120)
