add_executable(pools_test
  elements_test.cpp
  resolve_element_size_test.cpp
  pool_test.cpp
  dirty_set_test.cpp
  element_json_test.cpp
  journal_format_test.cpp
)
target_link_libraries(pools_test PRIVATE aquapool_pools GTest::gtest_main aquapool_warnings)
gtest_discover_tests(pools_test PROPERTIES LABELS "unit")
