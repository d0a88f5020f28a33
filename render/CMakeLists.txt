# The off-axis camera alone (Eigen, no GL), for the renderer and for the room checker
# (room/), which checks that every channel's projector gives one.
add_library(aquapool_camera STATIC camera.cpp)
target_link_libraries(aquapool_camera PUBLIC aquapool_pools Eigen3::Eigen PRIVATE aquapool_warnings)

add_library(aquapool_render
  droplet/bump_map.cpp
  droplet/droplet_physics.cpp
  droplet/droplet_simulation.cpp
  droplet/wet_map.cpp
  checkpoint.cpp
  effect_registry.cpp
  effects/curvilinear_smoothing.cpp
  effects/droplet_flow.cpp
  effects/droplet_trails.cpp
  effects/fan_rotation.cpp
  effects/ibl_gl.cpp
  effects/image_based_lighting.cpp
  effects/snow_accumulation.cpp
  effects/snowfall.cpp
  effects/turntable.cpp
  glsl_program.cpp
  ibl/bright_sources.cpp
  ibl/cap_irradiance.cpp
  ibl/irradiance.cpp
  ibl/irradiance_cache.cpp
  ibl/error_budget.cpp
  ibl/irradiance_error.cpp
  ibl/latlong.cpp
  ibl/panorama.cpp
  ibl/sh9.cpp
  image.cpp
  json_reader.cpp
  mesh/curvilinear.cpp
  mesh/mesh_file.cpp
  mesh/pn_triangles.cpp
  mesh/torus.cpp
  object_registry.cpp
  objects/bump_surface.cpp
  objects/daylight.cpp
  objects/fan.cpp
  objects/mesh_object.cpp
  objects/street.cpp
  egl_context.cpp
  gl_context.cpp
  gl_readback.cpp
  osmesa_context.cpp
  renderer.cpp
  scene_file.cpp
  snow/cover.cpp
  snow/flakes.cpp
  snow/normals.cpp
  snow/snow_field.cpp
  snow/snow_mesh.cpp
  snow/snow_state.cpp
  snow/triangulation.cpp
  view.cpp
  window_context.cpp
  world.cpp
)
# pools is used for its element types (projector, pipe, channel, eye) and, with protocol,
# for the checkpoints' byte encoding and crc32c (checkpoint.hpp). GL stays
# private: no public header names it; OSMesa and EGL are the two back ends. OpenEXR
# reads the lit-object scene's panoramas, assimp its meshes.
target_link_libraries(aquapool_render
  PUBLIC aquapool_camera aquapool_pools Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL PkgConfig::GLFW PkgConfig::X11 PkgConfig::OPENEXR PkgConfig::ASSIMP aquapool_warnings)

add_executable(aquapool-render aquapool_render_main.cpp)
target_link_libraries(aquapool-render PRIVATE aquapool_render CLI11::CLI11 aquapool_warnings)
set_target_properties(aquapool-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
