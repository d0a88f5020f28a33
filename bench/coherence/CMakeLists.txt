# coherence, cluster: whether the displays of a room show the same frame.
add_library(aquapool_bench_coherence cluster_run.cpp coherence_bench.cpp grab_instants.cpp pixel_classifier.cpp run.cpp
            screen_grabber.cpp)
target_link_libraries(aquapool_bench_coherence PUBLIC aquapool_bench_harness aquapool_node
                      PRIVATE aquapool_render PkgConfig::X11 PkgConfig::XEXT aquapool_warnings)
