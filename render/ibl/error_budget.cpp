#include "render/ibl/error_budget.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "render/ibl/irradiance_error.hpp"

namespace aquapool::render::ibl {

namespace {

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %%", 100 * fraction);
  return text;
}

struct StoredErrors {
  std::uint32_t radiance_width = 0;
  std::vector<double> errors;  // in the order of budget_candidates
};

// The errors file: the panorama's size on the first line (the candidates depend on it,
// and a hit must decode nothing), then one line per candidate, its settings_key and its
// error. Anything else (a missing or unparsable line, another candidate, an error that
// is not a finite number ≥ 0) is a miss.
std::optional<StoredErrors> read_errors(const std::filesystem::path& file, std::uint32_t width) {
  std::ifstream in(file);
  std::uint32_t w = 0, h = 0;
  if (!(in >> w >> h) || h == 0 || w != 2 * h) return std::nullopt;
  StoredErrors stored{w, {}};
  for (const auto& settings : budget_candidates(width, h)) {
    std::string key;
    double error = -1;
    if (!(in >> key >> error) || key != settings_key(settings) || !std::isfinite(error) || error < 0) {
      return std::nullopt;
    }
    stored.errors.push_back(error);
  }
  return stored;
}

std::string errors_text(const Panorama& radiance, const std::vector<Candidate>& measured) {
  std::ostringstream out;
  out.precision(17);
  out << radiance.width << " " << radiance.height << "\n";
  for (const auto& c : measured) out << settings_key(c.settings) << " " << c.error << "\n";
  return out.str();
}

}  // namespace

double estimated_cost(const IrradianceSettings& s, std::uint32_t radiance_width) {
  const double in = 0.5 * radiance_width * radiance_width, out = 0.5 * s.width * s.width;
  switch (s.method) {
    case IrradianceMethod::Brute: return in * out;
    case IrradianceMethod::Downsampled: return in + in / (static_cast<double>(s.downsample) * s.downsample) * out;
    case IrradianceMethod::Sh9: return 9 * in + 9 * out;
    case IrradianceMethod::MonteCarlo: return in + out * s.samples;
    // The split's two passes over the texels (a luminance, a threshold, a block each)
    // weigh about as much as SH9's projection did; SH9 of the filtered residual is
    // small; each light costs every normal.
    case IrradianceMethod::Sh9Lights: return 10 * in + out * (9 + s.max_lights);
  }
  return in * out;
}

std::vector<IrradianceSettings> budget_candidates(std::uint32_t width, std::uint32_t radiance_height) {
  IrradianceSettings base;
  base.width = width;
  std::vector<IrradianceSettings> all;
  base.method = IrradianceMethod::Sh9;
  all.push_back(base);
  base.method = IrradianceMethod::Sh9Lights;
  all.push_back(base);
  for (std::uint32_t factor : {16u, 8u, 4u, 2u}) {
    if (radiance_height % factor != 0) continue;
    base.method = IrradianceMethod::Downsampled;
    base.downsample = factor;
    all.push_back(base);
  }
  return all;
}

void check_budget(double max_error) {
  if (!(max_error > 0 && max_error <= 1)) {
    throw ErrorBudgetError("max_error must be a number in (0, 1] (a fraction: 0.01 is 1 %), got " +
                           std::to_string(max_error));
  }
}

Candidate pick_cheapest(const std::vector<Candidate>& measured, double max_error) {
  check_budget(max_error);
  const Candidate* best = nullptr;
  const Candidate* closest = nullptr;
  for (const auto& c : measured) {
    if (!closest || c.error < closest->error) closest = &c;
    if (c.error <= max_error && (!best || c.cost < best->cost)) best = &c;
  }
  if (best) return *best;
  if (!closest) throw ErrorBudgetError("max_error " + percent(max_error) + ": no method to choose from");
  throw ErrorBudgetError("max_error " + percent(max_error) + " is met by no method; the most accurate measured, " +
                         settings_key(closest->settings) + ", is " + percent(closest->error) + " off");
}

BudgetedIrradiance budgeted_irradiance(const std::filesystem::path& panorama_file, std::uint32_t width,
                                       double max_error, const std::filesystem::path& cache_dir) {
  check_budget(max_error);
  IrradianceSettings brute;
  brute.method = IrradianceMethod::Brute;
  brute.width = width;
  check_settings(brute);
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(content_hash(panorama_file)));
  const std::filesystem::path errors_file = cache_dir / (std::string(hash) + "-budget-w" + std::to_string(width) + ".err");
  BudgetedIrradiance result;
  if (const auto stored = read_errors(errors_file, width)) {
    result.errors = CacheOutcome::Hit;
    const auto candidates = budget_candidates(width, stored->radiance_width / 2);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      result.measured.push_back({candidates[i], estimated_cost(candidates[i], stored->radiance_width), stored->errors[i]});
    }
  } else {
    const Panorama radiance = load_panorama(panorama_file);
    const Panorama reference = compute_irradiance(radiance, brute);
    for (const auto& settings : budget_candidates(width, radiance.height)) {
      const double error = settings.method == IrradianceMethod::Brute
                               ? 0.0
                               : relative_error(compute_irradiance(radiance, settings), reference).mean;
      result.measured.push_back({settings, estimated_cost(settings, radiance.width), error});
    }
    create_cache_dir(cache_dir);
    store_cache_file(errors_file, errors_text(radiance, result.measured));
  }
  result.chosen = pick_cheapest(result.measured, max_error);
  result.irradiance = cached_irradiance(panorama_file, result.chosen.settings, cache_dir);
  return result;
}

}  // namespace aquapool::render::ibl
