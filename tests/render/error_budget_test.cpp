// The error budget: the pick between measured candidates (cheapest that meets the
// budget, a clear refusal when none does, broken budgets rejected), the cost order, and
// the measurement on a real panorama, cached beside the maps.

#include "render/ibl/error_budget.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "render/ibl/irradiance_error.hpp"

namespace aquapool::render::ibl {
namespace {

const std::filesystem::path kWorlds = "/usr/share/blender/datafiles/studiolights/world";

Candidate candidate(IrradianceMethod method, std::uint32_t downsample, double cost, double error) {
  IrradianceSettings s;
  s.method = method;
  s.width = 64;
  s.downsample = downsample;
  return {s, cost, error};
}

const std::vector<Candidate> kMeasured{
    candidate(IrradianceMethod::Sh9, 4, 10, 0.08),
    candidate(IrradianceMethod::Sh9Lights, 4, 20, 0.004),
    candidate(IrradianceMethod::Downsampled, 16, 15, 0.012),
    candidate(IrradianceMethod::Downsampled, 2, 900, 0.0001),
};

TEST(ErrorBudgetTest, PicksTheCheapestCandidateThatMeetsTheBudget) {
  const struct {
    double max_error;
    const char* expected;
  } cases[] = {
      {0.1, "sh9-w64"},              // all meet: the cheapest
      {0.02, "downsampled-w64-d16"}, // sh9 misses; of the two that meet, the cheaper
      {0.01, "sh9_lights-w64-l1024"},
      {0.004, "sh9_lights-w64-l1024"},  // the budget is inclusive
      {0.001, "downsampled-w64-d2"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(settings_key(pick_cheapest(kMeasured, c.max_error).settings), c.expected) << c.max_error;
  }
}

TEST(ErrorBudgetTest, ABudgetNothingMeetsIsRefusedNamingTheBestReachable) {
  try {
    pick_cheapest(kMeasured, 1e-6);
    ADD_FAILURE() << "a budget of 1e-6 was met";
  } catch (const ErrorBudgetError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("max_error 0.0001 % is met by no method"), std::string::npos) << message;
    EXPECT_NE(message.find("downsampled-w64-d2, is 0.01 % off"), std::string::npos) << message;
  }
}

TEST(ErrorBudgetTest, BrokenBudgetsAreRejectedNamingMaxError) {
  for (const double budget : {0.0, -0.01, 1.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      pick_cheapest(kMeasured, budget);
      ADD_FAILURE() << budget << " accepted";
    } catch (const ErrorBudgetError& e) {
      EXPECT_NE(std::string(e.what()).find("max_error must be a number in (0, 1]"), std::string::npos) << e.what();
    }
  }
}

// The order the cost model gives on a Blender panorama (1024 × 512) at 64 × 32:
// SH9, then SH9 with lights or down-sampling by 16, then the finer down-samplings.
TEST(ErrorBudgetTest, CandidatesCostMoreAsTheyGetFiner) {
  const auto all = budget_candidates(64, 512);
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all[0].method, IrradianceMethod::Sh9);
  EXPECT_LT(estimated_cost(all[0], 1024), estimated_cost(all[1], 1024));
  for (std::size_t i = 3; i < all.size(); ++i) {
    EXPECT_LT(estimated_cost(all[i - 1], 1024), estimated_cost(all[i], 1024)) << settings_key(all[i]);
  }
  EXPECT_EQ(budget_candidates(64, 24).size(), 5u);  // 24 rows: down-sampling by 8, 4 and 2 only
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("aqp-budget-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(ErrorBudgetTest, MeasuresOncePerPanoramaAndTheChoiceMeetsTheBudget) {
  const auto dir = temp_dir("measure");
  const auto panorama = kWorlds / "night.exr";
  const auto first = budgeted_irradiance(panorama, 16, 0.01, dir);
  EXPECT_EQ(first.errors, CacheOutcome::Miss);
  EXPECT_LE(first.chosen.error, 0.01);
  // The chosen map really is that close to brute force.
  IrradianceSettings brute;
  brute.method = IrradianceMethod::Brute;
  brute.width = 16;
  const Panorama reference = compute_irradiance(load_panorama(panorama), brute);
  EXPECT_NEAR(relative_error(first.irradiance.map, reference).mean, first.chosen.error, 1e-6);
  const std::uint64_t loads = panorama_load_count();
  const auto second = budgeted_irradiance(panorama, 16, 0.01, dir);
  EXPECT_EQ(second.errors, CacheOutcome::Hit);
  EXPECT_EQ(panorama_load_count(), loads);  // errors and map from the cache: nothing decoded
  EXPECT_EQ(settings_key(second.chosen.settings), settings_key(first.chosen.settings));
  EXPECT_EQ(second.irradiance.map.rgb, first.irradiance.map.rgb);
  EXPECT_THROW(budgeted_irradiance(panorama, 16, 1e-9, dir), ErrorBudgetError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aquapool::render::ibl
