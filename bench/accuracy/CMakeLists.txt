# accuracy: every knob's time and error as one report, through the scene benches' cores.
add_library(aquapool_bench_accuracy accuracy_bench.cpp accuracy_report.cpp cluster_knobs.cpp irradiance_knobs.cpp
            pattern_pictures.cpp scene_knobs.cpp tracking_knobs.cpp)
target_link_libraries(aquapool_bench_accuracy PUBLIC aquapool_bench_harness
  PRIVATE aquapool_bench_scenes aquapool_bench_latency aquapool_bench_coherence aquapool_bench_faults aquapool_tracking
  aquapool_render CLI11::CLI11 aquapool_warnings)
