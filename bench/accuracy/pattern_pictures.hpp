#pragma once
// The snow paper's figures 2–4 redone: scenes/snow.json with face normals (the one
// method that sees the triangulation) at a coarse cell, once per pattern, drawn by
// aquapool-render after ten simulated minutes of snowfall, close over the road. Writes the scene variants and
// the PNGs under `dir`.

#include <filesystem>
#include <vector>

#include "bench/accuracy/accuracy_report.hpp"

namespace aquapool::bench::accuracy {

// Throws std::runtime_error when aquapool-render fails, naming its log.
std::vector<Picture> render_pattern_pictures(const std::filesystem::path& scene, const std::filesystem::path& dir);

}  // namespace aquapool::bench::accuracy
