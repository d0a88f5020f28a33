# aquapool-console: the room's displays in a browser (docs/CONSOLE.md).
add_library(aquapool_console console_room.cpp console_server.cpp display_view.cpp http_routes.cpp login_gate.cpp
            node_status_feed.cpp page.cpp room_sampler.cpp step_watch.cpp tap_display_source.cpp thumbnail.cpp websocket_push.cpp)
# node: the frame tap and the node status (and, through it, the client library); render: the one stb_image_write (the JPEG
# encoder); server: the handshake's Authenticator and the token file.
target_link_libraries(aquapool_console PUBLIC aquapool_node aquapool_server aquapool_room nlohmann_json::nlohmann_json
                      PRIVATE aquapool_render Boost::headers spdlog::spdlog aquapool_warnings)

add_executable(aquapool-console main.cpp)
target_link_libraries(aquapool-console PRIVATE aquapool_console CLI11::CLI11 spdlog::spdlog aquapool_warnings)
set_target_properties(aquapool-console PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# GCC 12 reports a "potential null pointer dereference" inside Boost 1.74's Asio
# scheduler wherever accept or signal operations are instantiated (as in server/).
set_source_files_properties(console_server.cpp main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
