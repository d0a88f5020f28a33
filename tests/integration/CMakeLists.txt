# Real aquapoold child processes on 127.0.0.1 (tests/support/server_process.hpp).
add_executable(client_integration_test
  client_integration_test.cpp
  client_transport_integration_test.cpp
  ctl_integration_test.cpp
)
target_link_libraries(client_integration_test
  PRIVATE aquapool_client aquapool_test_support nlohmann_json::nlohmann_json GTest::gtest_main aquapool_warnings)
target_compile_definitions(client_integration_test PRIVATE AQUAPOOL_CTL_PATH="$<TARGET_FILE:aquapool-ctl>"
                          AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
add_dependencies(client_integration_test aquapool-ctl)
# The transport suite's "dds" instantiation, only where the DDS transport is built.
if(CycloneDDS_FOUND)
  target_compile_definitions(client_integration_test PRIVATE AQUAPOOL_WITH_DDS=1)
  target_sources(client_integration_test PRIVATE ctl_dds_integration_test.cpp)
endif()
gtest_discover_tests(client_integration_test PROPERTIES LABELS "integration" TIMEOUT 120)

# The journal, the limits and the metrics (docs/JOURNAL.md, docs/SERVER.md).
add_executable(durability_integration_test
  durability_integration_test.cpp
  limits_metrics_integration_test.cpp
)
target_link_libraries(durability_integration_test
  PRIVATE aquapool_client aquapool_test_support GTest::gtest_main aquapool_warnings)
target_compile_definitions(durability_integration_test PRIVATE AQUAPOOL_CTL_PATH="$<TARGET_FILE:aquapool-ctl>")
add_dependencies(durability_integration_test aquapool-ctl aquapoold)
# Prometheus's linter (Debian's prometheus package, which deploy/install-deps.sh installs)
# checks the metrics endpoint's text.
find_program(AQUAPOOL_PROMTOOL promtool)
if(AQUAPOOL_PROMTOOL)
  target_compile_definitions(durability_integration_test PRIVATE AQUAPOOL_PROMTOOL_PATH="${AQUAPOOL_PROMTOOL}")
else()
  message(STATUS "promtool not found: the metrics endpoint is not linted (install prometheus)")
endif()
gtest_discover_tests(durability_integration_test PROPERTIES LABELS "integration" TIMEOUT 300)
