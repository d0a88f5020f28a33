# The room config (docs/ROOM.md): parsed and checked offline, for `aquapool-ctl room
# check` and whatever brings a room up, and the plan of what runs where. No sockets,
# no GL.
add_library(aquapool_room STATIC room_config.cpp room_plan.cpp)
target_link_libraries(aquapool_room PUBLIC aquapool_pools nlohmann_json::nlohmann_json
                      PRIVATE aquapool_server_config aquapool_camera aquapool_warnings)

# The room's projectors and pipes, written into their pools (for room up and the benches).
add_library(aquapool_room_pools STATIC room_pools.cpp)
target_link_libraries(aquapool_room_pools PUBLIC aquapool_room aquapool_client PRIVATE aquapool_warnings)

# The lifecycle (`aquapool-ctl room up|status|logs|restart|down`): the plan started
# through each host's agent, the displays followed through aquapoold's node-status pool.
add_library(aquapool_room_control STATIC node_status_watch.cpp room_control.cpp)
target_link_libraries(aquapool_room_control PUBLIC aquapool_room aquapool_client aquapool_node_status
                      PRIVATE aquapool_agent aquapool_room_pools aquapool_warnings)
