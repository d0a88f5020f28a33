# The clock-offset estimate, pure arithmetic: the client's clock sync and the DDS
# barrier's time base both use it.
add_library(aquapool_clock_sync STATIC clock_sync.cpp)
target_include_directories(aquapool_clock_sync PUBLIC $<BUILD_INTERFACE:${AQUAPOOL_SOURCE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aquapool>)
target_link_libraries(aquapool_clock_sync PRIVATE aquapool_warnings)

# Where the data files are (client/data_files.hpp): the client's --dds-config names and
# the DDS transport's default config, and the benches' default scenes and room.
add_library(aquapool_data_files STATIC data_files.cpp)
target_include_directories(aquapool_data_files PUBLIC $<BUILD_INTERFACE:${AQUAPOOL_SOURCE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aquapool>)
target_link_libraries(aquapool_data_files PRIVATE aquapool_warnings)

add_library(aquapool_client
  client.cpp
  make_transport.cpp
  replica.cpp
  server_address.cpp
  tcp/client_handshake.cpp
  tcp/connection.cpp
  tcp/direct_calls.cpp
  tcp/event_loop.cpp
  tcp/ready_gate.cpp
  tcp/request_table.cpp
  tcp/resync.cpp
  tcp_transport.cpp
  transport_cli.cpp
)
target_link_libraries(aquapool_client
  PUBLIC aquapool_pools aquapool_protocol aquapool_clock_sync aquapool_data_files Threads::Threads
  PRIVATE CLI11::CLI11 spdlog::spdlog aquapool_warnings)
if(CycloneDDS_FOUND)
  add_subdirectory(dds)
endif()

add_executable(aquapool-ctl ctl/main.cpp ctl/agent_commands.cpp ctl/commands.cpp ctl/room_check.cpp ctl/room_commands.cpp)
target_link_libraries(aquapool-ctl PRIVATE aquapool_client aquapool_room aquapool_room_control aquapool_agent CLI11::CLI11 spdlog::spdlog
                      aquapool_warnings)
set_target_properties(aquapool-ctl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(aquapool_client_example examples/mirror_pool.cpp)
target_link_libraries(aquapool_client_example PRIVATE aquapool_client CLI11::CLI11 aquapool_warnings)
set_target_properties(aquapool_client_example PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(aquapool-animator animator/main.cpp)
target_link_libraries(aquapool-animator PRIVATE aquapool_client CLI11::CLI11 spdlog::spdlog aquapool_warnings)
set_target_properties(aquapool-animator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
