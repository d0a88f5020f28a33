add_executable(console_test console_room_test.cpp display_view_test.cpp step_watch_test.cpp thumbnail_test.cpp
               http_routes_test.cpp login_gate_test.cpp tap_display_source_test.cpp websocket_push_test.cpp)
target_link_libraries(console_test PRIVATE aquapool_console aquapool_render GTest::gtest_main aquapool_warnings)
target_compile_definitions(console_test PRIVATE AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
gtest_discover_tests(console_test PROPERTIES LABELS "unit")

# A real aquapool-console (and, for the browser, a real one-host room from
# aquapool-bench cluster) on 127.0.0.1; the browser tests skip where chromium is missing.
add_executable(console_integration_test console_integration_test.cpp console_browser_integration_test.cpp)
target_link_libraries(console_integration_test
  PRIVATE aquapool_bench_harness aquapool_node aquapool_protocol aquapool_test_support Boost::headers
          nlohmann_json::nlohmann_json GTest::gtest_main aquapool_warnings)
target_compile_definitions(console_integration_test PRIVATE AQUAPOOL_CONSOLE="$<TARGET_FILE:aquapool-console>"
  AQUAPOOL_BENCH="$<TARGET_FILE:aquapool-bench>" AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
add_dependencies(console_integration_test aquapool-console aquapool-bench)
gtest_discover_tests(console_integration_test PROPERTIES LABELS "integration" TIMEOUT 180
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")
