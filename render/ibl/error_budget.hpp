#pragma once
// An error budget that picks the irradiance method: a scene states what error it
// accepts (`"max_error": 0.01` on image_based_lighting) instead of a method, and gets
// the cheapest method that meets it on its panorama.
//
// The error is the mean relative luminance error over the sphere of normals against
// brute force at the same map width (irradiance_error.hpp): 0.01 is 1 %. Each
// candidate's error is measured once per panorama (content hash) and map width and kept
// beside the maps in the irradiance cache, so the next start reads eight numbers instead
// of computing brute force again.
//
// "Cheapest" is an operation count of each method (estimated_cost), not a timing: every
// render node of a room must pick the same method for the same panorama, whatever its
// machine or load was while it measured.
//
// The pure parts (the candidates, their cost, the pick) take values; budgeted_irradiance
// does the measuring and the file I/O. Not thread-safe; call it once per scene build.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/ibl/irradiance.hpp"
#include "render/ibl/irradiance_cache.hpp"
#include "render/ibl/panorama.hpp"

namespace aquapool::render::ibl {

// No candidate meets the budget, or the budget itself is not a number in (0, 1]. The
// message names `max_error`, the budget and, when none meets it, the best reachable.
class ErrorBudgetError : public PanoramaError {
 public:
  using PanoramaError::PanoramaError;
};

struct Candidate {
  IrradianceSettings settings;
  double cost = 0;   // estimated_cost
  double error = 0;  // mean relative error against brute force
};

// Multiply-adds for the settings on a radiance map of radiance_width × radiance_width/2.
double estimated_cost(const IrradianceSettings& settings, std::uint32_t radiance_width);

// What the budget chooses between, for a map `width` wide from a panorama of
// `radiance_height` rows: sh9, sh9_lights, down-sampled brute force by 16, 8, 4 and 2
// (those that divide the height). Brute force is the reference, not a candidate: a
// budget tighter than every candidate asks for the reference itself, and a scene that
// wants it states `"method": "brute"`.
std::vector<IrradianceSettings> budget_candidates(std::uint32_t width, std::uint32_t radiance_height);

// Throws ErrorBudgetError unless 0 < max_error ≤ 1.
void check_budget(double max_error);

// The cheapest candidate whose error is ≤ max_error; on equal cost the first given.
// Throws ErrorBudgetError for a bad budget or when none meets it.
Candidate pick_cheapest(const std::vector<Candidate>& measured, double max_error);

struct BudgetedIrradiance {
  CachedIrradiance irradiance;  // the chosen method's map
  Candidate chosen;
  std::vector<Candidate> measured;
  CacheOutcome errors = CacheOutcome::Miss;  // whether the errors came from the cache
};

// Measures (or reads) every candidate's error on the panorama, picks the cheapest that
// meets max_error and returns its map through cached_irradiance. Throws
// ErrorBudgetError, and PanoramaError for the panorama or the cache.
BudgetedIrradiance budgeted_irradiance(const std::filesystem::path& panorama_file, std::uint32_t width,
                                       double max_error, const std::filesystem::path& cache_dir);

}  // namespace aquapool::render::ibl
