# Helpers shared by the integration tests that run real aquapoold (and other binaries).
add_library(aquapool_test_support STATIC eventually.cpp process.cpp run_command.cpp server_process.cpp)
target_include_directories(aquapool_test_support PUBLIC ${AQUAPOOL_SOURCE_ROOT})
target_compile_definitions(aquapool_test_support PRIVATE AQUAPOOLD_PATH="$<TARGET_FILE:aquapoold>")
target_link_libraries(aquapool_test_support PUBLIC GTest::gtest PRIVATE aquapool_warnings)
add_dependencies(aquapool_test_support aquapoold)
