#include "bench/scenes/ibl_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/stats.hpp"
#include "client/data_files.hpp"
#include "render/ibl/irradiance.hpp"
#include "render/ibl/irradiance_error.hpp"
#include "render/ibl/latlong.hpp"
#include "render/ibl/panorama.hpp"

namespace aquapool::bench::scenes {

using harness::Report;
using harness::Series;
using harness::Table;
using harness::fixed;
using harness::summarize;

namespace {

using render::ibl::IrradianceMethod;
using render::ibl::IrradianceSettings;
using render::ibl::Panorama;

const std::filesystem::path kBlenderWorlds = "/usr/share/blender/datafiles/studiolights/world";

struct Timed {
  Panorama map;
  double median_ms = 0;
};

// Repeats fast methods so that their median means something; the brute force once or
// twice (it takes seconds).
Timed timed_irradiance(const Panorama& radiance, const IrradianceSettings& settings) {
  std::vector<double> ms;
  Timed result;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  for (int run = 0; run < 15 && (run < 1 || std::chrono::steady_clock::now() < deadline); ++run) {
    const auto start = std::chrono::steady_clock::now();
    result.map = render::ibl::compute_irradiance(radiance, settings);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  result.median_ms = summarize(ms).p50;
  return result;
}

std::vector<IrradianceSettings> knobs(std::uint32_t width) {
  std::vector<IrradianceSettings> all;
  for (std::uint32_t factor : {2u, 4u, 8u, 16u}) all.push_back({IrradianceMethod::Downsampled, width, factor, 1, 1});
  all.push_back({IrradianceMethod::Sh9, width, 1, 1, 1});
  for (std::uint32_t lights : {256u, 1024u, 4096u}) all.push_back({IrradianceMethod::Sh9Lights, width, 1, 1, 1, lights});
  for (std::uint32_t n : {16u, 64u, 256u, 1024u}) all.push_back({IrradianceMethod::MonteCarlo, width, 1, n, 1});
  return all;
}

std::string knob_label(const IrradianceSettings& s) {
  switch (s.method) {
    case IrradianceMethod::Downsampled: return "downsample " + std::to_string(s.downsample);
    case IrradianceMethod::MonteCarlo: return std::to_string(s.samples) + " samples";
    case IrradianceMethod::Sh9Lights: return std::to_string(s.max_lights) + " lights";
    default: return "-";
  }
}

}  // namespace

int run_irradiance_command(const IrradianceCommandOptions& o) {
  IrradianceSettings settings{render::ibl::parse_method(o.method), o.width, o.downsample, o.samples, o.seed, o.max_lights};
  render::ibl::SanitizeReport report;
  const Panorama radiance = render::ibl::load_panorama(o.panorama, &report);
  const auto start = std::chrono::steady_clock::now();
  const Panorama map = render::ibl::compute_irradiance(radiance, settings);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  render::ibl::write_pfm(map, o.out);
  std::cout << o.panorama.string() << " (" << radiance.width << "x" << radiance.height << ", " << report.total()
            << " NaN/Inf/negative values replaced) -> " << o.out.string() << ": " << render::ibl::settings_key(settings)
            << ", " << map.width << "x" << map.height << " in " << fixed(ms, 1) << " ms\n";
  return 0;
}

void run_irradiance_accuracy(const IblBenchOptions& options, Report& report) {
  std::vector<std::filesystem::path> panoramas = options.panoramas;
  if (panoramas.empty()) {
    for (const char* name : {"city", "courtyard", "forest", "interior", "night", "studio", "sunrise", "sunset"}) {
      panoramas.push_back(kBlenderWorlds / (std::string(name) + ".exr"));
    }
  }
  Table table({"panorama", "input", "width", "method", "knob", "precompute_ms", "speedup_vs_brute", "mean_rel_err_%",
               "rms_rel_err_%", "max_rel_err_%"});
  // For the plot: per (method, knob, width) the medians over panoramas.
  std::map<std::string, std::vector<std::pair<double, double>>> cost_and_error;
  std::map<std::string, std::string> series_of;
  for (const auto& path : panoramas) {
    const Panorama radiance = render::ibl::load_panorama(path);
    const std::string input = std::to_string(radiance.width) + "x" + std::to_string(radiance.height);
    for (std::uint32_t width : options.widths) {
      const Timed reference = timed_irradiance(radiance, {IrradianceMethod::Brute, width, 1, 1, 1});
      table.add_row({path.stem().string(), input, std::to_string(width), "brute", "-", fixed(reference.median_ms, 2),
                     "1", "0", "0", "0"});
      for (const auto& settings : knobs(width)) {
        if (settings.method == IrradianceMethod::Downsampled && radiance.height % settings.downsample != 0) continue;
        const Timed t = timed_irradiance(radiance, settings);
        const render::ibl::IrradianceError e = render::ibl::relative_error(t.map, reference.map);
        const std::string method(render::ibl::method_name(settings.method));
        table.add_row({path.stem().string(), input, std::to_string(width), method, knob_label(settings),
                       fixed(t.median_ms, 3), fixed(reference.median_ms / t.median_ms, 0), fixed(100 * e.mean, 3),
                       fixed(100 * e.rms, 3), fixed(100 * e.max, 3)});
        const std::string key = method + " " + knob_label(settings) + " w" + std::to_string(width);
        cost_and_error[key].push_back({t.median_ms, 100 * e.mean});
        series_of[key] = method + " w" + std::to_string(width);
      }
      std::cerr << "  " << path.stem().string() << " w" << width << " done\n";
    }
  }
  report.table("irradiance precompute: time and error against brute force at the same map width "
               "(relative luminance error over the sphere of normals: mean and RMS weighted by solid angle, worst normal)",
               table, "ibl_accuracy.csv");

  std::map<std::string, Series> series;
  for (const auto& [key, points] : cost_and_error) {
    std::vector<double> ms, err;
    for (const auto& [t, e] : points) {
      ms.push_back(t);
      err.push_back(e);
    }
    Series& s = series[series_of[key]];
    s.title = series_of[key];
    s.x.push_back(summarize(ms).p50);
    s.y.push_back(summarize(err).p50);
  }
  std::vector<Series> lines;
  for (auto& entry : series) {
    const Series& s = entry.second;
    // One line per method, from its cheapest knob to its dearest.
    std::vector<std::size_t> order(s.x.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
    Series sorted{s.title, {}, {}};
    for (std::size_t i : order) {
      sorted.x.push_back(s.x[i]);
      sorted.y.push_back(s.y[i]);
    }
    lines.push_back(sorted);
  }
  report.plot("ibl_accuracy.png",
              {.title = "Irradiance map: precompute time against error (median over panoramas)",
               .x_label = "precompute time, ms",
               .y_label = "mean relative error against brute force, %",
               .log_x = true,
               .log_y = true},
              lines);
}

int run_ibl_bench(const IblBenchOptions& options) {
  Report report(options.out_dir, std::cout);
  if (!options.skip_accuracy) run_irradiance_accuracy(options, report);
  if (!options.skip_frames) run_lit_frame_times(options, report);
  report.print_written();

  return 0;
}

harness::Command add_irradiance_command(CLI::App& app) {
  const auto options = std::make_shared<IrradianceCommandOptions>();
  auto* command = app.add_subcommand("irradiance", "compute one irradiance map of a panorama, write it as .pfm (float)");
  command->add_option("--panorama", options->panorama, "lat-long .exr or .hdr")->required()
      ->check(CLI::ExistingFile);
  command->add_option("--method", options->method, "brute, downsampled, sh9, monte_carlo, sh9_lights")
      ->capture_default_str();
  command->add_option("--width", options->width, "map width (height = width / 2)")->capture_default_str();
  command->add_option("--downsample", options->downsample, "downsampled: box factor")->capture_default_str();
  command->add_option("--samples", options->samples, "monte_carlo: samples per normal")->capture_default_str();
  command->add_option("--seed", options->seed, "monte_carlo: seed")->capture_default_str();
  command->add_option("--max-lights", options->max_lights, "sh9_lights: bright blocks taken out as lights")
      ->capture_default_str();
  command->add_option("--out", options->out, "the .pfm to write")->required();
  return {command, [options] { return run_irradiance_command(*options); }};
}

harness::Command add_ibl_command(CLI::App& app) {
  const auto options = std::make_shared<IblBenchOptions>();
  options->scene = client::data_file("scenes/lit-object.json");
  auto* command = app.add_subcommand("ibl", "irradiance methods against brute force; lit-object frame times; subdivision");
  command->add_option("--panoramas", options->panoramas, "panoramas (default: Blender's studio-light worlds)");
  command->add_option("--widths", options->widths, "irradiance map widths")->capture_default_str();
  command->add_option("--frames", options->frames, "measured frames per frame-time row")->check(CLI::Range(1u, 10000u))
      ->capture_default_str();
  command->add_option("--scene", options->scene, "lit-object scene (lit-torus.json beside it)")->check(CLI::ExistingFile)
      ->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where tables, CSV and plots go");
  command->add_flag("--skip-accuracy", options->skip_accuracy, "frame times and subdivision only");
  command->add_flag("--skip-frames", options->skip_frames, "irradiance accuracy only");
  return {command, [options] { return run_ibl_bench(*options); }};
}

}  // namespace aquapool::bench::scenes
