# One sample of every message type, shared with the decoder fuzzer's corpus generator.
add_library(aquapool_protocol_samples STATIC sample_messages.cpp)
target_include_directories(aquapool_protocol_samples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aquapool_protocol_samples PUBLIC aquapool_protocol PRIVATE aquapool_warnings)

add_executable(protocol_test
  access_rights_test.cpp
  round_trip_test.cpp
  stream_decode_test.cpp
  malformed_test.cpp
  error_test.cpp
  hex_test.cpp
  wire_types_test.cpp
  clock_domain_test.cpp
  rate_grid_test.cpp
)
target_link_libraries(protocol_test PRIVATE aquapool_protocol_samples aquapool_protocol GTest::gtest_main aquapool_warnings)
gtest_discover_tests(protocol_test PROPERTIES LABELS "unit")
