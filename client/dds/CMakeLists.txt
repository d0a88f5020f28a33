# The Cyclone DDS transport; only built where find_package(CycloneDDS) succeeded.
idlc_generate(TARGET aquapool_dds_topics FILES pool_topics.idl sync_topics.idl)
# The generated C types, compiled once (an idlc target hands its sources to every
# target that links it) for the transport and for tests that write raw samples.
add_library(aquapool_dds_types STATIC)
# The topics target and its generated headers are build-tree only: an installed
# client library carries the compiled types, and no header of the API names them.
target_link_libraries(aquapool_dds_types PRIVATE $<BUILD_INTERFACE:aquapool_dds_topics> PUBLIC CycloneDDS::ddsc)
target_include_directories(aquapool_dds_types PUBLIC
  $<BUILD_INTERFACE:$<TARGET_PROPERTY:aquapool_dds_topics,INTERFACE_INCLUDE_DIRECTORIES>>)

add_library(aquapool_client_dds STATIC
  barrier_view.cpp commit_assembler.cpp dds_call.cpp dds_entity.cpp dds_qos.cpp dds_transport.cpp dds_waitset.cpp
  ranked_mutex.cpp silence_watch.cpp sync_channels.cpp writer_credentials.cpp writer_rights.cpp)
target_link_libraries(aquapool_client_dds
  PUBLIC aquapool_pools aquapool_protocol aquapool_clock_sync aquapool_data_files Threads::Threads
  PRIVATE aquapool_dds_types OpenSSL::Crypto spdlog::spdlog aquapool_warnings)
target_include_directories(aquapool_client_dds PUBLIC $<BUILD_INTERFACE:${AQUAPOOL_SOURCE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aquapool>)

target_link_libraries(aquapool_client PRIVATE aquapool_client_dds)
target_compile_definitions(aquapool_client PRIVATE AQUAPOOL_WITH_DDS=1)
