#include "render/objects/street.hpp"

#include <GL/gl.h>

#include <array>

#include "render/json_reader.hpp"
#include "render/objects/daylight.hpp"

namespace aquapool::render {

namespace {

constexpr double kHalfLength = 10;          // the street runs from x = -10 to 10
constexpr double kRoadNear = -3, kRoadFar = 3;
constexpr double kPavementFar = 6;          // the houses' fronts
constexpr double kHouseDepth = 6;
constexpr double kWallHeight = 3;
constexpr double kVergeFar = -8;            // bare ground in front of the road

// Opaque snow depth per material (§3.3): dark asphalt shows through a thin layer
// longer than pale paving or tiles.
constexpr float kRoadOpaque = 0.10f, kPavementOpaque = 0.08f, kRoofOpaque = 0.06f;

using Rgb = std::array<float, 3>;
constexpr Rgb kAsphalt{0.20f, 0.20f, 0.22f}, kPaving{0.50f, 0.48f, 0.45f}, kKerbStone{0.62f, 0.62f, 0.60f},
    kVerge{0.16f, 0.20f, 0.13f}, kTiles{0.42f, 0.16f, 0.12f}, kWindow{0.10f, 0.13f, 0.20f}, kDoor{0.25f, 0.15f, 0.08f};

struct House {
  double min_x, max_x;
  bool ridge_along_x;
  double rise;
  Rgb walls;
};
constexpr std::array<House, 2> kHouses{{{-9, -1.5, true, 2.0, {0.66f, 0.36f, 0.26f}},
                                        {1.5, 9, false, 1.8, {0.78f, 0.70f, 0.52f}}}};

void color(const Rgb& c) { glColor3f(c[0], c[1], c[2]); }

// An axis-aligned quad with one normal; corners counter-clockwise seen from the normal.
void quad(const Eigen::Vector3d& n, std::initializer_list<Eigen::Vector3d> corners) {
  glBegin(GL_QUADS);
  glNormal3d(n[0], n[1], n[2]);
  for (const auto& p : corners) glVertex3d(p[0], p[1], p[2]);
  glEnd();
}

void horizontal(double y, double x0, double x1, double z0, double z1) {
  quad({0, 1, 0}, {{x0, y, z0}, {x0, y, z1}, {x1, y, z1}, {x1, y, z0}});
}

void box_walls(double x0, double x1, double y0, double y1, double z0, double z1) {
  quad({0, 0, -1}, {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}});
  quad({0, 0, 1}, {{x0, y0, z1}, {x0, y1, z1}, {x1, y1, z1}, {x1, y0, z1}});
  quad({-1, 0, 0}, {{x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}});
  quad({1, 0, 0}, {{x1, y0, z0}, {x1, y0, z1}, {x1, y1, z1}, {x1, y1, z0}});
}

void triangle(const Eigen::Vector3d& n, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  glBegin(GL_TRIANGLES);
  glNormal3d(n[0], n[1], n[2]);
  for (const auto* p : {&a, &b, &c}) glVertex3d((*p)[0], (*p)[1], (*p)[2]);
  glEnd();
}

void draw_house(const House& h, double ground) {
  const double z0 = kPavementFar, z1 = kPavementFar + kHouseDepth;
  const double eaves = ground + kWallHeight, ridge = eaves + h.rise;
  color(h.walls);
  box_walls(h.min_x, h.max_x, ground, eaves, z0, z1);
  const double mid_x = (h.min_x + h.max_x) / 2, mid_z = (z0 + z1) / 2;
  if (h.ridge_along_x) {
    triangle({-1, 0, 0}, {h.min_x, eaves, z0}, {h.min_x, ridge, mid_z}, {h.min_x, eaves, z1});
    triangle({1, 0, 0}, {h.max_x, eaves, z0}, {h.max_x, eaves, z1}, {h.max_x, ridge, mid_z});
    color(kTiles);
    const Eigen::Vector3d front = Eigen::Vector3d(0, mid_z - z0, -h.rise).normalized();
    const Eigen::Vector3d back = Eigen::Vector3d(0, z1 - mid_z, h.rise).normalized();
    quad(front, {{h.min_x, eaves, z0}, {h.max_x, eaves, z0}, {h.max_x, ridge, mid_z}, {h.min_x, ridge, mid_z}});
    quad(back, {{h.min_x, ridge, mid_z}, {h.max_x, ridge, mid_z}, {h.max_x, eaves, z1}, {h.min_x, eaves, z1}});
  } else {
    triangle({0, 0, -1}, {h.min_x, eaves, z0}, {h.max_x, eaves, z0}, {mid_x, ridge, z0});
    triangle({0, 0, 1}, {h.min_x, eaves, z1}, {mid_x, ridge, z1}, {h.max_x, eaves, z1});
    color(kTiles);
    const Eigen::Vector3d west = Eigen::Vector3d(-h.rise, mid_x - h.min_x, 0).normalized();
    const Eigen::Vector3d east = Eigen::Vector3d(h.rise, h.max_x - mid_x, 0).normalized();
    quad(west, {{h.min_x, eaves, z0}, {mid_x, ridge, z0}, {mid_x, ridge, z1}, {h.min_x, eaves, z1}});
    quad(east, {{mid_x, ridge, z0}, {h.max_x, eaves, z0}, {h.max_x, eaves, z1}, {mid_x, ridge, z1}});
  }
  // Windows and a door on the street front, a hair in front of the wall.
  const double front = z0 - 0.01, width = h.max_x - h.min_x;
  color(kWindow);
  for (double f : {0.15, 0.62}) {
    const double x = h.min_x + f * width;
    quad({0, 0, -1}, {{x, ground + 1.6, front}, {x + 0.23 * width, ground + 1.6, front},
                      {x + 0.23 * width, ground + 2.6, front}, {x, ground + 2.6, front}});
  }
  color(kDoor);
  const double door = h.min_x + 0.44 * width;
  quad({0, 0, -1}, {{door, ground, front}, {door + 0.9, ground, front}, {door + 0.9, ground + 2.0, front},
                    {door, ground + 2.0, front}});
}

}  // namespace

Street::Street(std::string id, double kerb_height) : SceneObject(std::move(id)), kerb_height_(kerb_height) {
  const double length = 2 * kHalfLength;
  covers_.push_back({.name = "road", .min_x = -kHalfLength, .min_z = kRoadNear, .size_x = length,
                     .size_z = kRoadFar - kRoadNear, .base_y = 0, .ridge = snow::Ridge::None, .ridge_rise = 0,
                     .opaque_depth = kRoadOpaque, .walls = {}});
  snow::CoverSpec pavement{.name = "pavement", .min_x = -kHalfLength, .min_z = kRoadFar, .size_x = length,
                           .size_z = kPavementFar - kRoadFar, .base_y = kerb_height_, .ridge = snow::Ridge::None,
                           .ridge_rise = 0, .opaque_depth = kPavementOpaque, .walls = {}};
  for (const House& h : kHouses) pavement.walls.push_back({.side = snow::Side::MaxZ, .from = h.min_x, .to = h.max_x});
  covers_.push_back(std::move(pavement));
  for (const House& h : kHouses) {
    covers_.push_back({.name = h.min_x < 0 ? "roof_west" : "roof_east", .min_x = h.min_x, .min_z = kPavementFar,
                       .size_x = h.max_x - h.min_x, .size_z = kHouseDepth, .base_y = kerb_height_ + kWallHeight,
                       .ridge = h.ridge_along_x ? snow::Ridge::AlongX : snow::Ridge::AlongZ, .ridge_rise = h.rise,
                       .opaque_depth = kRoofOpaque, .walls = {}});
  }
}

std::vector<snow::KerbSpec> Street::kerbs() const {
  return {{.low = 0, .high = 1, .low_side = snow::Side::MaxZ, .high_side = snow::Side::MinZ}};
}

void Street::draw(const DrawContext&) const {
  enable_daylight();
  const double l = kHalfLength;
  color(kVerge);
  horizontal(0, -l - 20, l + 20, kVergeFar - 30, kRoadNear);
  horizontal(0, -l - 20, -l, kRoadNear, kPavementFar + kHouseDepth + 30);
  horizontal(0, l, l + 20, kRoadNear, kPavementFar + kHouseDepth + 30);
  horizontal(0, -l, l, kPavementFar, kPavementFar + kHouseDepth + 30);
  color(kAsphalt);
  horizontal(0, -l, l, kRoadNear, kRoadFar);
  color(kPaving);
  horizontal(kerb_height_, -l, l, kRoadFar, kPavementFar);
  color(kKerbStone);
  quad({0, 0, -1}, {{-l, 0, kRoadFar}, {l, 0, kRoadFar}, {l, kerb_height_, kRoadFar}, {-l, kerb_height_, kRoadFar}});
  for (const House& h : kHouses) draw_house(h, kerb_height_);
}

std::unique_ptr<SceneObject> make_street(const ObjectSpec& spec, const Scene&) {
  JsonReader params(spec.params, spec.path);
  const std::string id = params.string("id");
  const double kerb = params.number("kerb_height", 0.15);
  if (!(kerb >= 0.02 && kerb <= 0.5)) params.fail("kerb_height", "must be in [0.02, 0.5] m, got " + std::to_string(kerb));
  params.finish({"type"});
  return std::make_unique<Street>(id, kerb);
}

}  // namespace aquapool::render
