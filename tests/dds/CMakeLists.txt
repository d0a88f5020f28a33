# Built only with Cyclone DDS (docs/DDS.md); without it the DDS transport does not exist.
if(NOT CycloneDDS_FOUND)
  return()
endif()

add_executable(commit_assembler_test commit_assembler_test.cpp)
target_link_libraries(commit_assembler_test PRIVATE aquapool_client_dds GTest::gtest_main aquapool_warnings)
gtest_discover_tests(commit_assembler_test PROPERTIES LABELS "unit")

add_executable(aquapool-dds-peer dds_peer_main.cpp)
target_link_libraries(aquapool-dds-peer PRIVATE aquapool_client CLI11::CLI11 aquapool_warnings)

add_executable(dds_transport_test dds_transport_test.cpp)
target_link_libraries(dds_transport_test PRIVATE aquapool_client GTest::gtest_main aquapool_warnings)
target_compile_definitions(dds_transport_test PRIVATE AQUAPOOL_DDS_PEER="$<TARGET_FILE:aquapool-dds-peer>")
add_dependencies(dds_transport_test aquapool-dds-peer)
gtest_discover_tests(dds_transport_test PROPERTIES LABELS "integration")
