#include "bench/accuracy/pattern_pictures.hpp"

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/harness/child_process.hpp"

namespace aquapool::bench::accuracy {

namespace {

constexpr const char* kPatterns[] = {"uniform", "alternating", "paper"};
constexpr double kCell = 0.5;               // coarse, so each triangle spans pixels
constexpr std::uint64_t kTick = 6000;       // ten simulated minutes
constexpr const char* kSize = "480x360";

std::filesystem::path write_variant(const std::filesystem::path& scene, const std::filesystem::path& dir,
                                    const std::string& pattern) {
  std::ifstream in(scene);
  nlohmann::json j = nlohmann::json::parse(in);
  for (auto& effect : j.at("effects")) {
    if (effect.at("type") == "snow_accumulation") {
      effect["normals"] = "faces";
      effect["pattern"] = pattern;
      effect["cell_size"] = kCell;
    }
    // The flakes in the air would hide the snow's surface: drawn 1 mm, they still fall.
    if (effect.at("type") == "snowfall") effect["flake_size"] = 0.001;
  }
  // Close over the road, where the snow's shading fills the picture.
  j["view"] = {{"eye", {0, 2.5, -5}}, {"screen_center", {0, 0, 1.5}}, {"screen_height", 5}, {"near", 0.5}, {"far", 200}};
  const auto path = dir / ("snow-pattern-" + pattern + ".json");
  std::ofstream(path) << j.dump(2) << "\n";
  return path;
}

}  // namespace

std::vector<Picture> render_pattern_pictures(const std::filesystem::path& scene, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<Picture> pictures;
  for (const std::string pattern : kPatterns) {
    const auto variant = write_variant(scene, dir, pattern);
    const std::string png = "snow-pattern-" + pattern + ".png";
    const std::string log = (dir / ("render-" + pattern + ".log")).string();
    harness::ChildProcess render({.program = harness::executable_dir() + "/aquapool-render",
                                  .args = {"--scene", variant.string(), "--tick", std::to_string(kTick), "--size",
                                           kSize, "--out", (dir / png).string()},
                                  .env = {},
                                  .netns = {},
                                  .log_file = log});
    if (render.wait(std::chrono::minutes(2)) != 0) {
      throw std::runtime_error("aquapool-render failed on " + variant.string() + "; see " + log);
    }
    pictures.push_back({pattern, png});
  }
  return pictures;
}

}  // namespace aquapool::bench::accuracy
