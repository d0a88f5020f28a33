add_executable(agent_unit_test supervisor_test.cpp process_log_test.cpp process_table_file_test.cpp)
target_link_libraries(agent_unit_test PRIVATE aquapool_agent GTest::gtest_main aquapool_warnings)
gtest_discover_tests(agent_unit_test PROPERTIES LABELS "unit")

# A real aquapool-agent on 127.0.0.1.
add_executable(agent_integration_test agent_integration_test.cpp)
target_link_libraries(agent_integration_test PRIVATE aquapool_agent aquapool_test_support GTest::gtest_main aquapool_warnings)
target_compile_definitions(agent_integration_test PRIVATE AQUAPOOL_AGENT="$<TARGET_FILE:aquapool-agent>"
                          AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}"
                          AQUAPOOL_CTL="$<TARGET_FILE:aquapool-ctl>")
add_dependencies(agent_integration_test aquapool-agent aquapool-ctl aquapoold)
gtest_discover_tests(agent_integration_test PROPERTIES LABELS "integration" TIMEOUT 120)
find_program(AQUAPOOL_PROMTOOL promtool)
if(AQUAPOOL_PROMTOOL)
  target_compile_definitions(agent_integration_test PRIVATE AQUAPOOL_PROMTOOL_PATH="${AQUAPOOL_PROMTOOL}")
endif()
