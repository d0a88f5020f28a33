# The config file's schema alone (pools declared up front, roles), for aquapoold and
# for the room checker (room/), which checks a room's server section offline.
add_library(aquapool_server_config STATIC pool_shape.cpp server_config.cpp)
target_link_libraries(aquapool_server_config PUBLIC aquapool_pools aquapool_protocol nlohmann_json::nlohmann_json
                      PRIVATE aquapool_warnings)

add_library(aquapool_server
  authenticator.cpp
  barrier.cpp
  barrier_service.cpp
  change_history.cpp
  journal.cpp
  journal_file.cpp
  listener.cpp
  metrics.cpp
  metrics_http.cpp
  pool_registry.cpp
  port_file.cpp
  server.cpp
  session.cpp
  session_manager.cpp
  timeout_sweep.cpp
  token_file.cpp
)
target_link_libraries(aquapool_server
  PUBLIC aquapool_server_config aquapool_pools aquapool_protocol Boost::headers OpenSSL::Crypto spdlog::spdlog nlohmann_json::nlohmann_json
         Threads::Threads
  PRIVATE aquapool_warnings)

# The systemd notifications (service_notifier.hpp) are aquapoold's, not the library's.
add_executable(aquapoold main.cpp service_notifier.cpp)
target_link_libraries(aquapoold PRIVATE aquapool_server PkgConfig::SYSTEMD CLI11::CLI11 aquapool_warnings)
set_target_properties(aquapoold PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# GCC 12 reports a "potential null pointer dereference" inside Boost 1.74's Asio
# scheduler (scheduler.ipp, compensating_work_started) wherever accept or signal
# operations are instantiated; the warning is in Boost, not here.
set_source_files_properties(listener.cpp main.cpp metrics_http.cpp service_notifier.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
