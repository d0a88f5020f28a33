// The snow effects in a World, without GL: determinism over ticks (a late node holds
// the same snow as one that stepped every tick), the hard cases of snowfall, bad
// parameters, and "only what the scene calls for".

#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "render/effects/snow_accumulation.hpp"
#include "render/error.hpp"
#include "render/scene_file.hpp"
#include "render/snow/flakes.hpp"
#include "render/world.hpp"

namespace aquapool::render {
namespace {

using nlohmann::json;

const std::string kSource = AQUAPOOL_SOURCE_DIR;

json street_scene(const json& accumulation, const json& snowfall) {
  json effects = json::array({accumulation});
  if (!snowfall.is_null()) effects.push_back(snowfall);
  return {{"name", "t"}, {"objects", json::array({{{"type", "street"}}})}, {"effects", effects}};
}

json accumulation(json extra = json::object()) {
  json j = {{"type", "snow_accumulation"}, {"cell_size", 0.5}};
  j.update(extra);
  return j;
}

json snowfall(json extra = json::object()) {
  json j = {{"type", "snowfall"}, {"flakes", 400}, {"intensity", 2.0}, {"seconds_per_tick", 0.5}};
  j.update(extra);
  return j;
}

// The street and the snow effects built from one scene as World builds them, kept
// reachable so the test can read the snow.
struct SnowRig {
  explicit SnowRig(const json& scene_json) : scene(parse_scene(scene_json)) {
    for (const auto& spec : scene.objects) objects.push_back(builtin_objects().create(spec, scene));
    for (const auto& spec : scene.effects) effects.push_back(builtin_effects().create(spec, scene));
    const WorldParts parts{.objects = objects, .effects = effects};
    for (const auto& e : effects) e->connect(parts);
    snow = parts.effects_of_type<SnowAccumulation>().front();
  }
  void step_to(std::uint64_t tick) {
    for (const auto& e : effects) e->step({.tick = tick, .data = {}});
  }
  const snow::SnowField& field() const { return snow->field(); }

  Scene scene;
  std::vector<std::unique_ptr<SceneObject>> objects;
  std::vector<std::unique_ptr<Effect>> effects;
  SnowAccumulation* snow = nullptr;
};

struct Totals {
  double depth = 0, max = 0;
  bool finite = true, negative = false;
};

Totals totals(const snow::SnowField& f) {
  Totals t;
  for (std::size_t c = 0; c < f.cover_count(); ++c) {
    const snow::SnowCover& cover = f.cover(c);
    for (std::size_t p = 0; p < static_cast<std::size_t>(cover.columns()) * cover.rows(); ++p) {
      const float d = cover.depth(p);
      t.depth += d;
      t.max = std::max(t.max, static_cast<double>(d));
      t.finite = t.finite && std::isfinite(d);
      t.negative = t.negative || d < 0;
    }
  }
  return t;
}

bool same_snow(const snow::SnowField& a, const snow::SnowField& b) {
  if (a.cover_count() != b.cover_count()) return false;
  for (std::size_t c = 0; c < a.cover_count(); ++c) {
    const auto n = static_cast<std::size_t>(a.cover(c).columns()) * a.cover(c).rows();
    for (std::size_t p = 0; p < n; ++p) {
      if (a.cover(c).depth(p) != b.cover(c).depth(p)) return false;
    }
  }
  return true;
}

TEST(SnowSceneTest, ANodeThatJumpsToTickTHoldsTheSnowOfOneThatSawEveryTick) {
  const json scene = street_scene(accumulation(), snowfall());
  SnowRig every(scene), late(scene), skipping(scene);
  for (std::uint64_t t = 0; t <= 600; ++t) every.step_to(t);
  for (std::uint64_t t = 0; t <= 600; t += 37) skipping.step_to(t);
  skipping.step_to(600);
  late.step_to(600);
  EXPECT_GT(totals(every.field()).depth, 0);
  EXPECT_TRUE(same_snow(every.field(), late.field()));
  EXPECT_TRUE(same_snow(every.field(), skipping.field()));
}

TEST(SnowSceneTest, ATickThatGoesBackReplaysFromTheStart) {
  const json scene = street_scene(accumulation(), snowfall());
  SnowRig back(scene), fresh(scene);
  back.step_to(500);
  back.step_to(200);
  fresh.step_to(200);
  EXPECT_TRUE(same_snow(back.field(), fresh.field()));
}

TEST(SnowSceneTest, AnotherSeedGivesOtherSnow) {
  SnowRig one(street_scene(accumulation(), snowfall({{"seed", 1}})));
  SnowRig two(street_scene(accumulation(), snowfall({{"seed", 2}})));
  one.step_to(300);
  two.step_to(300);
  EXPECT_FALSE(same_snow(one.field(), two.field()));
}

TEST(SnowSceneTest, HardCasesOfSnowfallStayFiniteNonNegativeAndBounded) {
  const struct {
    const char* name;
    json snowfall;
    bool expect_snow;
  } cases[] = {
      {"zero intensity", snowfall({{"intensity", 0}}), false},
      {"zero flakes", snowfall({{"flakes", 0}}), false},
      {"extreme intensity", snowfall({{"intensity", 100}, {"flakes", 20000}}), true},
      {"past max_tick", snowfall({{"max_tick", 0}}), false},
  };
  for (const auto& c : cases) {
    SnowRig rig(street_scene(accumulation({{"max_depth", 0.8}}), c.snowfall));
    rig.step_to(400);
    const Totals t = totals(rig.field());
    EXPECT_TRUE(t.finite) << c.name;
    EXPECT_FALSE(t.negative) << c.name;
    EXPECT_LE(t.max, static_cast<double>(0.8f)) << c.name;
    EXPECT_EQ(t.depth > 0, c.expect_snow) << c.name;
  }
}

TEST(SnowSceneTest, FlakesThatMissEveryCoverLeaveNoSnow) {
  snow::FlakeSettings settings;
  settings.sky_min_x = 50;  // the street ends at x = 10
  settings.intensity_m_per_hour = 5;
  snow::FlakeSystem flakes(settings);
  SnowRig rig(street_scene(accumulation(), json()));
  snow::SnowField& field = rig.snow->field();
  for (int t = 0; t < 300; ++t) flakes.step(field);
  EXPECT_EQ(flakes.landed(), 0u);
  EXPECT_GT(flakes.missed(), 0u);
  EXPECT_EQ(totals(field).depth, 0);
}

// A flake lands on the nearest point, and an edge point is nearest to half a cell:
// its deposits must count double, or every edge starves (and the road never reaches
// the kerb).
TEST(SnowSceneTest, EdgePointsGetAsMuchSnowAsInteriorOnes) {
  std::vector<std::unique_ptr<snow::SnowCover>> covers;
  snow::CoverSpec open_ground{.name = "open", .min_x = -4, .min_z = -4, .size_x = 8, .size_z = 8, .base_y = 0,
                              .ridge = snow::Ridge::None, .ridge_rise = 0, .opaque_depth = 0.05f, .walls = {}};
  covers.push_back(std::make_unique<snow::SnowCover>(
      open_ground, snow::CoverSettings{.cell_size = 0.5, .max_depth = 5, .edge_max_depth = 5, .wall_factor = 1}));
  snow::SnowField field(std::move(covers), {});
  snow::FlakeSettings settings;
  settings.sky_min_x = settings.sky_min_z = -6;
  settings.sky_size_x = settings.sky_size_z = 12;
  settings.flakes = 20000;
  snow::FlakeSystem flakes(settings);
  for (int t = 0; t < 2000; ++t) flakes.step(field);
  const snow::SnowCover& c = field.cover(0);
  double edge = 0, interior = 0;
  for (std::uint32_t k = 1; k + 1 < c.columns(); ++k) {
    edge += c.depth(c.index(k, 0));
    interior += c.depth(c.index(k, c.rows() / 2));
  }
  EXPECT_GT(interior, 0);
  EXPECT_NEAR(edge / interior, 1.0, 0.15);
}

TEST(SnowSceneTest, APresetCoverBuildsNoParticleSystemAndHoldsItsDepth) {
  const int flake_systems = snow::FlakeSystem::live_count();
  World world(load_scene(kSource + "/scenes/snow-preset.json"));
  EXPECT_EQ(snow::FlakeSystem::live_count(), flake_systems);
  EXPECT_GT(snow::SnowCover::live_count(), 0);
  for (std::uint64_t t = 0; t < 50; ++t) world.step({.tick = t, .data = {}});
  EXPECT_TRUE(world.data_pools().empty());
  SnowRig rig(street_scene(accumulation({{"preset_depth", 0.1}}), json()));
  const snow::SnowCover& road = rig.field().cover(0);
  EXPECT_FLOAT_EQ(road.depth(road.index(road.columns() / 2, road.rows() / 2)), 0.1f);
  EXPECT_FLOAT_EQ(road.depth(road.index(road.columns() / 2, 0)), 0.06f);  // edge maximum
}

TEST(SnowSceneTest, ASceneWithoutSnowBuildsNothingOfIt) {
  const int covers = snow::SnowCover::live_count(), flake_systems = snow::FlakeSystem::live_count();
  World world(load_scene(kSource + "/scenes/fan.json"));
  world.step({.tick = 1, .data = {}});
  EXPECT_EQ(snow::SnowCover::live_count(), covers);
  EXPECT_EQ(snow::FlakeSystem::live_count(), flake_systems);
  World snowy(load_scene(kSource + "/scenes/snow.json"));
  EXPECT_EQ(snow::SnowCover::live_count(), covers + 4);  // the street's four covers
  EXPECT_EQ(snow::FlakeSystem::live_count(), flake_systems + 1);
  EXPECT_EQ(snowy.data_pools(), std::vector<std::string>{"snow"});
}

TEST(SnowSceneTest, BadSnowScenesAreRefusedNamingTheField) {
  const struct {
    const char* name;
    json scene;
    const char* message;
  } cases[] = {
      {"cell size", street_scene(accumulation({{"cell_size", 0}}), json()), "effects[0].cell_size: must be"},
      {"tiny cell", street_scene(accumulation({{"cell_size", 0.001}}), json()), "effects[0].cell_size: must be in"},
      {"normals", street_scene(accumulation({{"normals", "magic"}}), json()), "effects[0].normals: must be single"},
      {"pattern", street_scene(accumulation({{"pattern", 3}}), json()), "effects[0].pattern"},
      {"negative preset", street_scene(accumulation({{"preset_depth", -1}}), json()), "effects[0].preset_depth"},
      {"misspelt key", street_scene(accumulation({{"cellsize", 1}}), json()), "effects[0]"},
      {"intensity", street_scene(accumulation(), snowfall({{"intensity", -1}})), "effects[1].intensity"},
      {"flakes", street_scene(accumulation(), snowfall({{"flakes", 5'000'000}})), "effects[1].flakes"},
      {"tick length", street_scene(accumulation(), snowfall({{"seconds_per_tick", 0}})), "effects[1].seconds_per_tick"},
      {"kerb", {{"name", "t"}, {"objects", json::array({{{"type", "street"}, {"kerb_height", 3}}})}, {"effects", json::array()}},
       "objects[0].kerb_height"},
      {"no street", {{"name", "t"}, {"objects", json::array({{{"type", "fan"}}})}, {"effects", json::array({accumulation()})}},
       "effects[0]: snow_accumulation needs a street"},
      {"no cover", {{"name", "t"}, {"objects", json::array({{{"type", "street"}}})}, {"effects", json::array({snowfall()})}},
       "effects[0]: snowfall needs exactly one snow_accumulation"},
  };
  for (const auto& c : cases) {
    try {
      World world(parse_scene(c.scene));
      ADD_FAILURE() << c.name << ": no error";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.name << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace aquapool::render
