#include "bench/accuracy/irradiance_knobs.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <string>

#include "bench/harness/stats.hpp"
#include "bench/harness/table.hpp"
#include "render/ibl/error_budget.hpp"
#include "render/ibl/irradiance.hpp"
#include "render/ibl/irradiance_error.hpp"
#include "render/ibl/panorama.hpp"

namespace aquapool::bench::accuracy {

namespace {

namespace ibl = render::ibl;

const std::filesystem::path kBlenderWorlds = "/usr/share/blender/datafiles/studiolights/world";
constexpr const char* kPanoramas[] = {"city", "courtyard", "forest", "interior", "night", "studio", "sunrise", "sunset"};
constexpr const char* kReference =
    "brute force at the same map width, 8 Blender panoramas (error: the worst panorama's; time: median of one "
    "computation per panorama, 1024x512 input)";

std::vector<ibl::IrradianceSettings> settings_at(std::uint32_t width, std::uint32_t radiance_height, bool monte_carlo) {
  std::vector<ibl::IrradianceSettings> all = ibl::budget_candidates(width, radiance_height);
  for (std::uint32_t lights : {256u, 4096u}) {
    ibl::IrradianceSettings s;
    s.method = ibl::IrradianceMethod::Sh9Lights;
    s.width = width;
    s.max_lights = lights;
    all.push_back(s);
  }
  if (monte_carlo) {
    for (std::uint32_t n : {64u, 256u, 1024u}) {
      ibl::IrradianceSettings s;
      s.method = ibl::IrradianceMethod::MonteCarlo;
      s.width = width;
      s.samples = n;
      all.push_back(s);
    }
  }
  return all;
}

double timed_ms(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// One knob per method, so each method's settings make one line of the plot.
std::string knob_of(const ibl::IrradianceSettings& s) {
  switch (s.method) {
    case ibl::IrradianceMethod::Brute: return "brute force (the reference)";
    case ibl::IrradianceMethod::Downsampled: return "downsampled x factor";
    case ibl::IrradianceMethod::Sh9: return "sh9";
    case ibl::IrradianceMethod::MonteCarlo: return "monte_carlo x samples";
    case ibl::IrradianceMethod::Sh9Lights: return "sh9_lights x max_lights";
  }
  return "?";
}

struct Measured {
  std::vector<double> ms, errors;
};

}  // namespace

std::vector<AccuracyRow> irradiance_rows(const IrradianceKnobOptions& o) {
  std::vector<AccuracyRow> rows;
  for (std::uint32_t width : o.widths) {
    std::map<std::string, Measured> by_key;
    std::vector<ibl::IrradianceSettings> order;
    Measured budget;
    std::map<std::string, int> budget_picks;
    for (const char* name : kPanoramas) {
      const ibl::Panorama radiance = ibl::load_panorama(kBlenderWorlds / (std::string(name) + ".exr"));
      ibl::IrradianceSettings brute;
      brute.method = ibl::IrradianceMethod::Brute;
      brute.width = width;
      ibl::Panorama reference;
      const double brute_ms = timed_ms([&] { reference = ibl::compute_irradiance(radiance, brute); });
      by_key[ibl::settings_key(brute)].ms.push_back(brute_ms);
      by_key[ibl::settings_key(brute)].errors.push_back(0);
      if (order.empty()) order.push_back(brute);
      std::vector<ibl::Candidate> candidates;
      std::map<std::string, double> ms_of;
      const auto all = settings_at(width, radiance.height, o.monte_carlo);
      for (const auto& settings : all) {
        ibl::Panorama map;
        const double ms = timed_ms([&] { map = ibl::compute_irradiance(radiance, settings); });
        const double error = ibl::relative_error(map, reference).mean;
        const std::string key = ibl::settings_key(settings);
        if (by_key.find(key) == by_key.end()) order.push_back(settings);
        by_key[key].ms.push_back(ms);
        by_key[key].errors.push_back(error);
        ms_of[key] = ms;
        candidates.push_back({settings, ibl::estimated_cost(settings, radiance.width), error});
      }
      // The budget chooses among its own candidates only, as a node does.
      const auto own = ibl::budget_candidates(width, radiance.height);
      candidates.resize(own.size());
      const ibl::Candidate chosen = ibl::pick_cheapest(candidates, o.default_budget);
      budget.ms.push_back(ms_of[ibl::settings_key(chosen.settings)]);
      budget.errors.push_back(chosen.error);
      ++budget_picks[std::string(ibl::method_name(chosen.settings.method)) +
                     (chosen.settings.method == ibl::IrradianceMethod::Downsampled
                          ? " " + std::to_string(chosen.settings.downsample)
                          : "")];
      std::cerr << "accuracy: irradiance " << name << " w" << width << " done\n";
    }
    for (const auto& settings : order) {
      const Measured& m = by_key[ibl::settings_key(settings)];
      rows.push_back({"lit-object", knob_of(settings), ibl::settings_key(settings), harness::summarize(m.ms).p50,
                      100 * *std::max_element(m.errors.begin(), m.errors.end()), "% mean relative error", kReference,
                      false});
    }
    std::string picks;
    for (const auto& [method, count] : budget_picks) picks += (picks.empty() ? "" : ", ") + method + " on " + std::to_string(count);
    rows.push_back({"lit-object", "error budget",
                    "max_error " + harness::fixed(o.default_budget, 3) + " at w" + std::to_string(width) + " (picks " + picks + ")",
                    harness::summarize(budget.ms).p50, 100 * *std::max_element(budget.errors.begin(), budget.errors.end()),
                    "% mean relative error", kReference, width == o.default_width});
  }
  return rows;
}

}  // namespace aquapool::bench::accuracy
