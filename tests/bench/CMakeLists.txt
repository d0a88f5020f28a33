add_executable(bench_unit_test pixel_classifier_test.cpp compare_sampler_test.cpp compare_link_test.cpp)
target_link_libraries(bench_unit_test PRIVATE aquapool_bench GTest::gtest_main aquapool_warnings)
gtest_discover_tests(bench_unit_test PROPERTIES LABELS "unit")

# Over Cyclone DDS (docs/DDS.md): the coherence bench and the room without aquapoold,
# and the multi-host run in network namespaces (root and iproute2, else exit 77: skipped).
if(CycloneDDS_FOUND)
  add_executable(bench_dds_integration_test coherence_dds_integration_test.cpp cluster_dds_integration_test.cpp)
  target_link_libraries(bench_dds_integration_test PRIVATE GTest::gtest_main aquapool_warnings)
  target_compile_definitions(bench_dds_integration_test PRIVATE AQUAPOOL_BENCH="$<TARGET_FILE:aquapool-bench>")
  add_dependencies(bench_dds_integration_test aquapool-bench)
  gtest_discover_tests(bench_dds_integration_test PROPERTIES LABELS "integration" TIMEOUT 240
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")

  add_test(NAME DdsMultihostIntegrationTest
    COMMAND aquapool-bench multihost --repeats 2 --away 1 --out ${CMAKE_CURRENT_BINARY_DIR}/multihost-test)
  set_tests_properties(DdsMultihostIntegrationTest PROPERTIES SKIP_RETURN_CODE 77 LABELS "integration" TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")
endif()

add_executable(coherence_integration_test coherence_integration_test.cpp)
target_link_libraries(coherence_integration_test PRIVATE GTest::gtest_main aquapool_warnings)
target_compile_definitions(coherence_integration_test PRIVATE AQUAPOOL_BENCH="$<TARGET_FILE:aquapool-bench>")
add_dependencies(coherence_integration_test aquapool-bench)
# The nodes render with OSMesa, whose one bounded leak tests/lsan.supp names.
gtest_discover_tests(coherence_integration_test PROPERTIES LABELS "integration" TIMEOUT 240
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")

add_executable(compare_integration_test compare_integration_test.cpp)
target_link_libraries(compare_integration_test PRIVATE GTest::gtest_main aquapool_warnings)
target_compile_definitions(compare_integration_test PRIVATE AQUAPOOL_BENCH="$<TARGET_FILE:aquapool-bench>")
add_dependencies(compare_integration_test aquapool-bench)
gtest_discover_tests(compare_integration_test PROPERTIES LABELS "integration" TIMEOUT 300)
