add_executable(node_test duration_window_test.cpp frame_tap_test.cpp state_history_test.cpp locked_grid_test.cpp
               node_status_test.cpp schedulers_test.cpp)
# The barrier schedulers meet at the server's own BarrierBoard on a synthetic timeline.
target_link_libraries(node_test PRIVATE aquapool_node aquapool_server aquapool_test_support GTest::gtest_main aquapool_warnings)
gtest_discover_tests(node_test PROPERTIES LABELS "unit")

# Real aquapoold and aquapool-node processes on 127.0.0.1.
add_executable(node_integration_test barrier_integration_test.cpp checkpoint_integration_test.cpp
               window_integration_test.cpp)
target_link_libraries(node_integration_test
  PRIVATE aquapool_client aquapool_node aquapool_test_support PkgConfig::X11 GTest::gtest_main aquapool_warnings)
target_compile_definitions(node_integration_test PRIVATE AQUAPOOL_NODE="$<TARGET_FILE:aquapool-node>"
  AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
add_dependencies(node_integration_test aquapool-node)
gtest_discover_tests(node_integration_test PROPERTIES LABELS "integration" TIMEOUT 120
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")
