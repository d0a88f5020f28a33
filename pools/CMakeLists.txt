add_library(aquapool_pools elements.cpp pool.cpp element_json.cpp crc32c.cpp journal_format.cpp)
target_link_libraries(aquapool_pools PUBLIC aquapool_protocol nlohmann_json::nlohmann_json PRIVATE aquapool_warnings)
