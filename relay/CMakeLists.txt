add_library(aquapool_relay
  fault_script.cpp
  relay.cpp
  relay_link.cpp
)
target_include_directories(aquapool_relay PUBLIC ${AQUAPOOL_SOURCE_ROOT})
target_link_libraries(aquapool_relay PUBLIC Boost::headers spdlog::spdlog Threads::Threads PRIVATE aquapool_warnings)

add_executable(aquapool-relay relay_main.cpp)
target_link_libraries(aquapool-relay PRIVATE aquapool_relay CLI11::CLI11 aquapool_warnings)
set_target_properties(aquapool-relay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The same GCC 12 warning inside Boost 1.74's Asio scheduler as in server/.
set_source_files_properties(relay.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
