add_library(aquapool_protocol error.cpp codec.cpp auth_proof.cpp access_rights.cpp clock_domain.cpp rate_grid.cpp)
target_include_directories(aquapool_protocol PUBLIC ${AQUAPOOL_SOURCE_ROOT})
target_link_libraries(aquapool_protocol PRIVATE aquapool_warnings OpenSSL::Crypto)
