add_executable(bench_unit_test stats_test.cpp report_test.cpp pixel_classifier_test.cpp compare_sampler_test.cpp compare_link_test.cpp
  accuracy_report_test.cpp cluster_knobs_test.cpp snow_flake_noise_test.cpp wake_floor_test.cpp)
target_link_libraries(bench_unit_test PRIVATE aquapool_bench_accuracy aquapool_bench_coherence aquapool_bench_compare
  aquapool_bench_latency aquapool_bench_scenes aquapool_test_support GTest::gtest_main aquapool_warnings)
gtest_discover_tests(bench_unit_test PROPERTIES LABELS "unit")

# Tests that run the real aquapool-bench binary (tests/support/process.hpp) and read
# what it wrote (bench_output.hpp).
function(add_bench_run_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE aquapool_test_support GTest::gtest_main aquapool_warnings)
  target_include_directories(${name} PRIVATE ${AQUAPOOL_SOURCE_ROOT})
  target_compile_definitions(${name} PRIVATE AQUAPOOL_BENCH="$<TARGET_FILE:aquapool-bench>")
  add_dependencies(${name} aquapool-bench)
endfunction()

# Over Cyclone DDS (docs/DDS.md): the coherence bench, the room and head tracking without aquapoold,
# the history-depth sweep, and the multi-host run in network namespaces (root and iproute2, else exit 77: skipped).
if(CycloneDDS_FOUND)
  add_bench_run_test(bench_dds_integration_test coherence_dds_integration_test.cpp cluster_dds_integration_test.cpp
    dds_depth_integration_test.cpp tracking_dds_integration_test.cpp)
  gtest_discover_tests(bench_dds_integration_test PROPERTIES LABELS "integration" TIMEOUT 240
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")

  add_test(NAME DdsMultihostIntegrationTest
    COMMAND aquapool-bench multihost --repeats 2 --away 1 --out ${CMAKE_CURRENT_BINARY_DIR}/multihost-test)
  set_tests_properties(DdsMultihostIntegrationTest PROPERTIES SKIP_RETURN_CODE 77 LABELS "integration" TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")
endif()

# A room through agents in three namespace hosts (docs/BENCH.md, "Room lifecycle"): up,
# two node kills, an agent killed and started again, down with nothing left; its exit
# code says whether every step did (root and iproute2, else exit 77: skipped).
add_test(NAME RoomLifecycleBenchTest
  COMMAND aquapool-bench room --hosts 3 --kills 2 --out ${CMAKE_CURRENT_BINARY_DIR}/room-test)
set_tests_properties(RoomLifecycleBenchTest PROPERTIES SKIP_RETURN_CODE 77 LABELS "integration" TIMEOUT 300
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")

add_bench_run_test(coherence_integration_test coherence_integration_test.cpp)
# The nodes render with OSMesa, whose one bounded leak tests/lsan.supp names.
gtest_discover_tests(coherence_integration_test PROPERTIES LABELS "integration" TIMEOUT 240
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")

add_bench_run_test(compare_integration_test compare_integration_test.cpp)
gtest_discover_tests(compare_integration_test PROPERTIES LABELS "integration" TIMEOUT 300)

# Impossible parameters, refused before anything is measured.
add_bench_run_test(bench_options_integration_test bench_options_integration_test.cpp)
gtest_discover_tests(bench_options_integration_test PROPERTIES LABELS "integration" TIMEOUT 120)
