# The config file's schema alone (pools declared up front, roles), for aquapoold and
# for the room checker (room/), which checks a room's server section offline.
add_library(aquapool_server_config STATIC pool_shape.cpp server_config.cpp)
target_link_libraries(aquapool_server_config PUBLIC aquapool_pools aquapool_protocol nlohmann_json::nlohmann_json
                      PRIVATE aquapool_warnings)

# io_uring, for a commit's fan-out in one system call (send_batch.hpp).
find_library(URING_LIBRARY uring REQUIRED)
find_path(URING_INCLUDE_DIR liburing.h REQUIRED)

add_library(aquapool_server
  authenticator.cpp
  barrier.cpp
  barrier_service.cpp
  change_history.cpp
  journal.cpp
  journal_file.cpp
  listener.cpp
  refusal_log.cpp
  metrics.cpp
  pool_registry.cpp
  port_file.cpp
  send_batch.cpp
  server.cpp
  session.cpp
  session_manager.cpp
  timeout_sweep.cpp
  token_file.cpp
)
target_link_libraries(aquapool_server
  PUBLIC aquapool_server_config aquapool_pools aquapool_protocol Boost::headers OpenSSL::Crypto spdlog::spdlog nlohmann_json::nlohmann_json
         Threads::Threads
  PRIVATE ${URING_LIBRARY} aquapool_warnings)
target_include_directories(aquapool_server PRIVATE ${URING_INCLUDE_DIR})

# The systemd notifications (service_notifier.hpp) are the daemons' (aquapoold,
# aquapool-agent), not the pool library's.
add_library(aquapool_service_notifier STATIC service_notifier.cpp)
target_link_libraries(aquapool_service_notifier PUBLIC aquapool_protocol Boost::headers PRIVATE PkgConfig::SYSTEMD spdlog::spdlog aquapool_warnings)

# The Prometheus endpoint (metrics_exporter.hpp, prometheus-cpp) is the daemons' too.
add_library(aquapool_metrics_exporter STATIC metrics_exporter.cpp)
target_link_libraries(aquapool_metrics_exporter PUBLIC aquapool_server Boost::headers PRIVATE prometheus-cpp::pull aquapool_warnings)

add_executable(aquapoold main.cpp)
target_link_libraries(aquapoold PRIVATE aquapool_server aquapool_service_notifier aquapool_metrics_exporter CLI11::CLI11
                      aquapool_warnings)
set_target_properties(aquapoold PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# GCC 12 reports a "potential null pointer dereference" inside Boost 1.74's Asio
# scheduler (scheduler.ipp, compensating_work_started) wherever accept or signal
# operations are instantiated; the warning is in Boost, not here.
set_source_files_properties(listener.cpp main.cpp service_notifier.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
