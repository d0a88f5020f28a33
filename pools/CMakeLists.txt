add_library(aquapool_pools elements.cpp pool.cpp element_json.cpp)
target_link_libraries(aquapool_pools PUBLIC aquapool_protocol nlohmann_json::nlohmann_json PRIVATE aquapool_warnings)
