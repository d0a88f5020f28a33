# Pose math, prediction, the feeds' formats and the sensor history: no sockets, so a
# render node can use it as it uses render/.
add_library(aquapool_tracking
  binding.cpp
  pose.cpp
  prediction.cpp
  prediction_score.cpp
  replay_file.cpp
  sample_line.cpp
  sensor_history.cpp
  stale_watch.cpp
  synthetic_walk.cpp
  tracking_config.cpp
)
target_link_libraries(aquapool_tracking
  PUBLIC aquapool_pools Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE aquapool_warnings)

add_executable(aquapool-tracker tracker_main.cpp udp_receiver.cpp)
target_link_libraries(aquapool-tracker PRIVATE aquapool_tracking aquapool_client CLI11::CLI11 spdlog::spdlog
                      aquapool_warnings)
set_target_properties(aquapool-tracker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
