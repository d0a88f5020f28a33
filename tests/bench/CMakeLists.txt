add_executable(bench_unit_test pixel_classifier_test.cpp compare_sampler_test.cpp compare_link_test.cpp)
target_link_libraries(bench_unit_test PRIVATE aquapool_bench GTest::gtest_main aquapool_warnings)
gtest_discover_tests(bench_unit_test PROPERTIES LABELS "unit")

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
