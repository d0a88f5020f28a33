add_executable(room_config_test room_config_test.cpp)
target_link_libraries(room_config_test PRIVATE aquapool_room GTest::gtest_main aquapool_warnings)
target_compile_definitions(room_config_test PRIVATE AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
gtest_discover_tests(room_config_test PROPERTIES LABELS "unit")

add_executable(room_plan_test room_plan_test.cpp)
target_link_libraries(room_plan_test PRIVATE aquapool_room GTest::gtest_main aquapool_warnings)
target_compile_definitions(room_plan_test PRIVATE AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
gtest_discover_tests(room_plan_test PROPERTIES LABELS "unit")

# A room brought up, followed, restarted and brought down through a real agent on
# 127.0.0.1, with a real aquapoold, animator and render nodes.
add_executable(room_control_integration_test room_control_integration_test.cpp)
target_link_libraries(room_control_integration_test PRIVATE aquapool_room_control aquapool_agent aquapool_test_support
                      GTest::gtest_main aquapool_warnings)
target_compile_definitions(room_control_integration_test PRIVATE AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}"
                          AQUAPOOL_AGENT="$<TARGET_FILE:aquapool-agent>" AQUAPOOL_CTL="$<TARGET_FILE:aquapool-ctl>")
add_dependencies(room_control_integration_test aquapool-agent aquapool-ctl aquapoold aquapool-node aquapool-animator)
gtest_discover_tests(room_control_integration_test PROPERTIES LABELS "integration" TIMEOUT 180)
