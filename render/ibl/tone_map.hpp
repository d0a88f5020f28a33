#pragma once
// From HDR radiance to a display value, the same on the CPU (per-vertex lighting) and
// in GLSL (per-pixel lighting and the background), so that the two modes differ only
// in where the map is looked up: exposure 2^stops, Reinhard's c / (1 + c) per channel,
// then display gamma 2.2. A Lambertian surface of albedo ρ under irradiance E has
// radiance ρ·E/π.

#include <cmath>
#include <string_view>

#include <Eigen/Core>

namespace aquapool::render::ibl {

inline Eigen::Vector3f tone_map(const Eigen::Vector3d& radiance, double exposure_scale) {
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) {
    const double v = radiance[c] * exposure_scale;
    out[c] = static_cast<float>(std::pow(v / (1 + v), 1 / 2.2));
  }
  return out;
}

// GLSL 1.20 of latlong.hpp's direction_to_uv and sample_bilinear (the texture repeats
// in u, clamps in v; the pole values and map height are uniforms) and of tone_map.
inline constexpr std::string_view kGlslLatLongAndToneMap = R"(
const float PI = 3.14159265358979;
uniform float exposure_scale;
uniform vec3 north_pole;
uniform vec3 south_pole;
uniform float map_height;
vec2 latlong_uv(vec3 d) {
  d = normalize(d);
  float theta = acos(clamp(d.y, -1.0, 1.0));
  float phi = atan(d.x, -d.z);
  return vec2((phi + PI) / (2.0 * PI), theta / PI);
}
vec3 lookup_latlong(sampler2D map, vec3 d) {
  vec2 uv = latlong_uv(d);
  float edge = 0.5 / map_height;
  vec3 c = texture2D(map, vec2(uv.x, clamp(uv.y, edge, 1.0 - edge))).rgb;
  if (uv.y < edge) return mix(north_pole, c, uv.y / edge);
  if (uv.y > 1.0 - edge) return mix(south_pole, c, (1.0 - uv.y) / edge);
  return c;
}
vec3 tone_map(vec3 radiance) {
  vec3 c = radiance * exposure_scale;
  return pow(c / (1.0 + c), vec3(1.0 / 2.2));
}
)";

}  // namespace aquapool::render::ibl
