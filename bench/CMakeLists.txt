# aquapool-bench: one library per folder, by what it measures (ARCHITECTURE.md). harness/
# is what every bench shares; a measurement folder uses harness/ and the project's
# libraries, compare/ also coherence/ (its Test B with render nodes), and accuracy/ the
# scene benches' cores (scenes/).
add_subdirectory(harness)
add_subdirectory(latency)
add_subdirectory(coherence)
add_subdirectory(faults)
add_subdirectory(dds)
add_subdirectory(compare)
add_subdirectory(scenes)
add_subdirectory(console)
add_subdirectory(accuracy)
add_subdirectory(room)

add_executable(aquapool-bench main.cpp)
target_link_libraries(aquapool-bench PRIVATE
  aquapool_bench_latency aquapool_bench_coherence aquapool_bench_faults aquapool_bench_dds aquapool_bench_compare
  aquapool_bench_scenes aquapool_bench_console aquapool_bench_accuracy aquapool_bench_room CLI11::CLI11 aquapool_warnings)
set_target_properties(aquapool-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The bench starts these from its own directory.
add_dependencies(aquapool-bench aquapoold aquapool-animator aquapool-node aquapool-tracker aquapool-relay
  aquapool-compare-peer aquapool-console aquapool-agent aquapool-render)
