add_executable(room_config_test room_config_test.cpp)
target_link_libraries(room_config_test PRIVATE aquapool_room GTest::gtest_main aquapool_warnings)
target_compile_definitions(room_config_test PRIVATE AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
gtest_discover_tests(room_config_test PROPERTIES LABELS "unit")
