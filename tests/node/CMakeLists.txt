add_executable(node_test frame_tap_test.cpp state_history_test.cpp)
target_link_libraries(node_test PRIVATE aquapool_node GTest::gtest_main aquapool_warnings)
gtest_discover_tests(node_test PROPERTIES LABELS "unit")
