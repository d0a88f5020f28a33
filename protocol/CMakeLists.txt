add_library(aquapool_protocol error.cpp codec.cpp auth_proof.cpp hex.cpp access_rights.cpp clock_domain.cpp rate_grid.cpp)
target_include_directories(aquapool_protocol PUBLIC $<BUILD_INTERFACE:${AQUAPOOL_SOURCE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aquapool>)
target_link_libraries(aquapool_protocol PRIVATE aquapool_warnings OpenSSL::Crypto)
