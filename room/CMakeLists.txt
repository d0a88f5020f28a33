# The room config (docs/ROOM.md): parsed and checked offline, for `aquapool-ctl room
# check` and whatever brings a room up. No sockets, no GL.
add_library(aquapool_room STATIC room_config.cpp)
target_link_libraries(aquapool_room PUBLIC aquapool_pools nlohmann_json::nlohmann_json
                      PRIVATE aquapool_server_config aquapool_camera aquapool_warnings)
