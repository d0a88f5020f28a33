#pragma once
// The lit-object scene's accuracy knobs against their cost:
//   irradiance  computes one irradiance map for any panorama and method and writes it
//               as a float PFM, so anyone can check it against their own reference;
//   ibl         every method and map resolution against brute force on Blender's
//               studio-light panoramas (precompute time, RMS and maximum relative error
//               over the sphere of normals), the 800×600 frame time per vertex, per pixel
//               and in the default light, and curvilinear subdivision level against the
//               analytic torus and frame time. Tables, CSV and plots under --out.

#include <filesystem>
#include <string>
#include <vector>

#include "bench/harness/command.hpp"
#include "bench/harness/report.hpp"


namespace aquapool::bench::scenes {

struct IrradianceCommandOptions {
  std::filesystem::path panorama, out;
  std::string method = "sh9";
  std::uint32_t width = 64, downsample = 4, samples = 256, max_lights = 64;
  std::uint64_t seed = 1;
};

int run_irradiance_command(const IrradianceCommandOptions& options);

struct IblBenchOptions {
  std::vector<std::filesystem::path> panoramas;  // empty: every Blender studio-light world
  std::vector<std::uint32_t> widths{32, 64};
  std::uint32_t frames = 60;
  std::filesystem::path scene;  // the lit-object scene of the frame-time rows
  std::filesystem::path out_dir = "out/ibl";
  bool skip_accuracy = false, skip_frames = false;
};

int run_ibl_bench(const IblBenchOptions& options);

// Parts of run_ibl_bench, each reporting its own tables and plots.
void run_irradiance_accuracy(const IblBenchOptions& options, harness::Report& report);
void run_lit_frame_times(const IblBenchOptions& options, harness::Report& report);

// `aquapool-bench irradiance`: adds the subcommand and its options to `app`.
harness::Command add_irradiance_command(CLI::App& app);

// `aquapool-bench ibl`: adds the subcommand and its options to `app`.
harness::Command add_ibl_command(CLI::App& app);

}  // namespace aquapool::bench::scenes
