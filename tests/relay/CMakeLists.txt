add_executable(relay_unit_tests fault_script_test.cpp)
target_link_libraries(relay_unit_tests PRIVATE aquapool_relay GTest::gtest_main aquapool_warnings)
gtest_discover_tests(relay_unit_tests PROPERTIES LABELS "unit")

# A real aquapoold (tests/support/server_process.hpp) behind the relay.
add_executable(relay_integration_tests
  bad_client_integration_test.cpp
  fault_integration_test.cpp
  relay_binary_test.cpp
  relay_integration_test.cpp
  resume_integration_test.cpp
)
target_link_libraries(relay_integration_tests
  PRIVATE aquapool_bench_faults aquapool_relay aquapool_client aquapool_test_support GTest::gtest_main aquapool_warnings)
target_compile_definitions(relay_integration_tests PRIVATE AQUAPOOL_RELAY_PATH="$<TARGET_FILE:aquapool-relay>")
add_dependencies(relay_integration_tests aquapool-relay)
gtest_discover_tests(relay_integration_tests PROPERTIES LABELS "integration" TIMEOUT 180)
