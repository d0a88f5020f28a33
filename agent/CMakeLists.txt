# aquapool-agent (docs/AGENT.md): the supervisor's bookkeeping and the logs without
# sockets (unit-tested), the control protocol's messages, and the server that runs
# them on one I/O thread.
add_library(aquapool_agent STATIC agent_client.cpp agent_server.cpp control_protocol.cpp process_log.cpp
            process_table_file.cpp supervisor.cpp)
target_link_libraries(aquapool_agent
  PUBLIC aquapool_server aquapool_protocol nlohmann_json::nlohmann_json Boost::headers
  PRIVATE OpenSSL::Crypto spdlog::spdlog aquapool_warnings)

add_executable(aquapool-agent main.cpp)
target_link_libraries(aquapool-agent PRIVATE aquapool_agent aquapool_service_notifier aquapool_metrics_exporter CLI11::CLI11 spdlog::spdlog aquapool_warnings)
set_target_properties(aquapool-agent PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set_source_files_properties(agent_server.cpp main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
