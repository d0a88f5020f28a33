# Helpers shared by the tests: the one way to wait for a condition (eventually.hpp),
# to start a real process (process.hpp), a real aquapoold (server_process.hpp) and a
# real aquapool-agent (agent_process.hpp);
# client_options.hpp and server_stats.hpp are headers for the tests that link the
# client or the protocol.
add_library(aquapool_test_support STATIC agent_process.cpp eventually.cpp process.cpp server_process.cpp)
target_include_directories(aquapool_test_support PUBLIC ${AQUAPOOL_SOURCE_ROOT})
target_compile_definitions(aquapool_test_support PRIVATE AQUAPOOLD_PATH="$<TARGET_FILE:aquapoold>"
                           AQUAPOOL_AGENT_PATH="$<TARGET_FILE:aquapool-agent>")
target_link_libraries(aquapool_test_support PUBLIC GTest::gtest PRIVATE aquapool_warnings)
add_dependencies(aquapool_test_support aquapoold aquapool-agent)
