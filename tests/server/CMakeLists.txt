add_executable(server_unit_tests
  auth_proof_test.cpp
  barrier_test.cpp
  change_history_test.cpp
  metrics_families_test.cpp
  pool_registry_test.cpp
  pool_registry_restore_test.cpp
  refusal_log_test.cpp
  send_batch_test.cpp
  server_config_test.cpp
  timeout_sweep_test.cpp
  token_file_test.cpp
)
target_link_libraries(server_unit_tests PRIVATE aquapool_server aquapool_metrics_exporter prometheus-cpp::core
                      GTest::gtest_main aquapool_warnings)
target_compile_definitions(server_unit_tests PRIVATE AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
gtest_discover_tests(server_unit_tests PROPERTIES LABELS "unit")

add_executable(server_integration_tests
  raw_client.cpp
  server_integration_test.cpp
  reply_queue_integration_test.cpp
  service_notify_integration_test.cpp
)
target_link_libraries(server_integration_tests
  PRIVATE aquapool_test_support aquapool_protocol Threads::Threads GTest::gtest_main aquapool_warnings)
gtest_discover_tests(server_integration_tests PROPERTIES LABELS "integration")
