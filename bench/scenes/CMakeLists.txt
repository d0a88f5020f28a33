# snow, droplet, irradiance, ibl: what each scene's accuracy knobs cost in time; present-cost:
# what a window costs each scene against off screen.
add_library(aquapool_bench_scenes droplet_bench.cpp ibl_bench.cpp lit_frame_bench.cpp present_cost_bench.cpp snow_bench.cpp
            snow_flake_noise.cpp torus_deviation.cpp)
target_link_libraries(aquapool_bench_scenes PUBLIC aquapool_bench_harness PRIVATE aquapool_render aquapool_warnings)
