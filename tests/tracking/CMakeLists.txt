add_executable(tracking_test binding_test.cpp feeds_test.cpp pose_test.cpp prediction_test.cpp prediction_score_test.cpp
  replay_test.cpp)
target_link_libraries(tracking_test PRIVATE aquapool_tracking aquapool_render GTest::gtest_main aquapool_warnings)
gtest_discover_tests(tracking_test PROPERTIES LABELS "unit")

# Real aquapoold, aquapool-tracker and aquapool-node processes on 127.0.0.1.
add_executable(tracker_integration_test tracker_integration_test.cpp)
target_link_libraries(tracker_integration_test
  PRIVATE aquapool_client aquapool_node aquapool_test_support GTest::gtest_main aquapool_warnings)
target_compile_definitions(tracker_integration_test PRIVATE AQUAPOOL_TRACKER="$<TARGET_FILE:aquapool-tracker>"
  AQUAPOOL_NODE="$<TARGET_FILE:aquapool-node>" AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
add_dependencies(tracker_integration_test aquapool-tracker aquapool-node)
gtest_discover_tests(tracker_integration_test PROPERTIES LABELS "integration" TIMEOUT 120
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")
