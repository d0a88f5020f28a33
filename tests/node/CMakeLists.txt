add_executable(node_test frame_tap_test.cpp state_history_test.cpp frame_times_test.cpp locked_grid_test.cpp
               node_status_test.cpp schedulers_test.cpp)
# The barrier schedulers meet at the server's own BarrierBoard on a synthetic timeline.
target_link_libraries(node_test PRIVATE aquapool_node aquapool_server GTest::gtest_main aquapool_warnings)
gtest_discover_tests(node_test PROPERTIES LABELS "unit")
