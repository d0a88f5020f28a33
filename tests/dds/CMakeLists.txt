# Built only with Cyclone DDS (docs/DDS.md); without it the DDS transport does not exist.
if(NOT CycloneDDS_FOUND)
  return()
endif()

add_executable(commit_assembler_test commit_assembler_test.cpp)
target_link_libraries(commit_assembler_test PRIVATE aquapool_client_dds GTest::gtest_main aquapool_warnings)
gtest_discover_tests(commit_assembler_test PROPERTIES LABELS "unit")

add_executable(aquapool-dds-peer dds_peer_main.cpp)
target_link_libraries(aquapool-dds-peer PRIVATE aquapool_client CLI11::CLI11 spdlog::spdlog aquapool_warnings)

add_executable(aquapool-dds-sync-peer dds_sync_peer_main.cpp)
target_link_libraries(aquapool-dds-sync-peer PRIVATE aquapool_client aquapool_client_dds CLI11::CLI11 spdlog::spdlog
  aquapool_warnings)

add_executable(dds_transport_test dds_transport_test.cpp dds_sync_test.cpp dds_rights_test.cpp dds_security_test.cpp
  writer_rights_test.cpp candidate_writer.cpp)
target_link_libraries(dds_transport_test PRIVATE aquapool_client aquapool_client_dds aquapool_test_support
  aquapool_dds_types spdlog::spdlog GTest::gtest_main aquapool_warnings)
target_compile_definitions(dds_transport_test PRIVATE
  AQUAPOOL_DDS_PEER="$<TARGET_FILE:aquapool-dds-peer>"
  AQUAPOOL_DDS_SYNC_PEER="$<TARGET_FILE:aquapool-dds-sync-peer>"
  AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
add_dependencies(dds_transport_test aquapool-dds-peer aquapool-dds-sync-peer)
gtest_discover_tests(dds_transport_test PROPERTIES LABELS "integration")

add_executable(dds_sync_unit_test barrier_view_test.cpp silence_watch_test.cpp writer_credentials_test.cpp)
target_link_libraries(dds_sync_unit_test PRIVATE aquapool_client_dds GTest::gtest_main aquapool_warnings)
gtest_discover_tests(dds_sync_unit_test PROPERTIES LABELS "unit")

add_executable(dds_wrapper_test dds_entity_test.cpp ranked_mutex_test.cpp)
target_link_libraries(dds_wrapper_test PRIVATE aquapool_client_dds aquapool_dds_types GTest::gtest_main
  aquapool_warnings)
gtest_discover_tests(dds_wrapper_test PROPERTIES LABELS "unit")
