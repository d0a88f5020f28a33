# Unit tests run anywhere; GL tests need an OSMesa context (ctest -L gl).
add_executable(render_unit_tests
  bump_map_test.cpp
  droplet_effects_test.cpp
  droplet_physics_test.cpp
  droplet_simulation_test.cpp
  camera_test.cpp
  checkpoint_test.cpp
  effect_registry_test.cpp
  fan_rotation_test.cpp
  image_test.cpp
  scene_file_test.cpp
  snow_cover_test.cpp
  snow_grid_test.cpp
  snow_scene_test.cpp
)
# The lit-object scene: irradiance, curvilinear triangles, meshes, the scene wiring.
target_sources(render_unit_tests PRIVATE bright_sources_test.cpp curvilinear_test.cpp error_budget_test.cpp ibl_test.cpp lit_scene_test.cpp mesh_file_test.cpp
  pn_triangles_test.cpp)
target_link_libraries(render_unit_tests PRIVATE aquapool_render GTest::gtest_main aquapool_warnings)
target_compile_definitions(render_unit_tests PRIVATE AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}")
# TIMEOUT: the ten-thousand-droplet stability run takes minutes under ASan on a busy machine.
gtest_discover_tests(render_unit_tests PROPERTIES LABELS "unit" TIMEOUT 900)

add_executable(render_gl_tests
  droplet_gl_test.cpp
  egl_gl_test.cpp
  golden_gl_test.cpp
  render_gl_test.cpp
  snow_gl_test.cpp
)
target_sources(render_gl_tests PRIVATE lit_gl_test.cpp)
target_link_libraries(render_gl_tests PRIVATE aquapool_render aquapool_test_support GTest::gtest_main aquapool_warnings)
target_compile_definitions(render_gl_tests PRIVATE
  AQUAPOOL_SOURCE_DIR="${AQUAPOOL_SOURCE_ROOT}"
  AQUAPOOL_RENDER_TOOL="$<TARGET_FILE:aquapool-render>"
  AQUAPOOL_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
add_dependencies(render_gl_tests aquapool-render)
# LSAN_OPTIONS only matters under AQUAPOOL_SANITIZER=address; see tests/lsan.supp.
gtest_discover_tests(render_gl_tests PROPERTIES
  LABELS "gl"
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${AQUAPOOL_SOURCE_ROOT}/tests/lsan.supp")
