#include "render/snow/snow_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aquapool::render::snow {

namespace {

double side_line(const SnowCover& c, Side side) {
  const CoverSpec& s = c.spec();
  switch (side) {
    case Side::MinX: return s.min_x;
    case Side::MaxX: return s.min_x + s.size_x;
    case Side::MinZ: return s.min_z;
    case Side::MaxZ: return s.min_z + s.size_z;
  }
  return 0;
}

}  // namespace

SnowField::SnowField(std::vector<std::unique_ptr<SnowCover>> covers, std::vector<KerbSpec> kerbs)
    : covers_(std::move(covers)) {
  for (const KerbSpec& k : kerbs) {
    if (k.low >= covers_.size() || k.high >= covers_.size() || k.low == k.high) {
      throw std::invalid_argument("snow kerb: covers " + std::to_string(k.low) + " and " + std::to_string(k.high) +
                                  " must be two different covers of " + std::to_string(covers_.size()));
    }
    const SnowCover& low = *covers_[k.low];
    const SnowCover& high = *covers_[k.high];
    Kerb kerb{.spec = k, .low_points = side_points(low, k.low_side), .high_points = side_points(high, k.high_side),
              .joined = {}};
    if (kerb.low_points.size() != kerb.high_points.size() ||
        std::abs(side_line(low, k.low_side) - side_line(high, k.high_side)) > 1e-6) {
      throw std::invalid_argument("snow kerb between \"" + low.spec().name + "\" and \"" + high.spec().name +
                                  "\": the two sides must lie on one line with as many points (" +
                                  std::to_string(kerb.low_points.size()) + " and " +
                                  std::to_string(kerb.high_points.size()) + ")");
    }
    // The road's snow along the kerb rises to the pavement's ground and no higher
    // until it joins.
    const float kerb_height = static_cast<float>(std::max(0.0, high.spec().base_y - low.spec().base_y));
    for (std::size_t p : kerb.low_points) covers_[k.low]->set_limit(p, kerb_height);
    kerb.joined.assign(kerb.low_points.size(), false);
    kerbs_.push_back(std::move(kerb));
  }
}

bool SnowField::over_a_cover(double x, double z) const {
  return std::any_of(covers_.begin(), covers_.end(), [&](const auto& c) { return c->nearest(x, z).has_value(); });
}

std::optional<SnowField::Landing> SnowField::landing(double x, double y, double z) const {
  for (std::size_t i = 0; i < covers_.size(); ++i) {
    const auto point = covers_[i]->nearest(x, z);
    if (point && y <= covers_[i]->top(*point)) return Landing{i, *point};
  }
  return std::nullopt;
}

void SnowField::deposit(const Landing& at, float amount) { covers_[at.cover]->deposit(at.point, amount); }

void SnowField::fill(float depth) {
  for (auto& c : covers_) c->fill(depth);
  settle();
}

void SnowField::settle() {
  for (Kerb& kerb : kerbs_) {
    SnowCover& low = *covers_[kerb.spec.low];
    SnowCover& high = *covers_[kerb.spec.high];
    for (std::size_t k = 0; k < kerb.low_points.size(); ++k) {
      const std::size_t lp = kerb.low_points[k], hp = kerb.high_points[k];
      if (!kerb.joined[k] && low.depth(lp) >= low.limit(lp)) {
        kerb.joined[k] = true;
        low.set_limit(lp, low.max_depth());
        high.set_limit(hp, high.max_depth());
      }
      if (!kerb.joined[k]) continue;
      // One top for both, the higher; each side stores it as a float depth above its
      // own ground, so the two tops agree to float rounding (well under a micrometre).
      const double top = std::max(low.top(lp), high.top(hp));
      low.set_depth(lp, static_cast<float>(top - low.ground(lp)));
      high.set_depth(hp, static_cast<float>(top - high.ground(hp)));
    }
  }
}

void SnowField::restore(const std::vector<CoverState>& covers, const std::vector<std::vector<bool>>& joins) {
  bool fits = covers.size() == covers_.size() && joins.size() == kerbs_.size();
  for (std::size_t i = 0; fits && i < covers.size(); ++i) {
    fits = covers[i].depth.size() == static_cast<std::size_t>(covers_[i]->columns()) * covers_[i]->rows() && covers[i].limit.size() == covers[i].depth.size();
  }
  for (std::size_t k = 0; fits && k < joins.size(); ++k) fits = joins[k].size() == kerbs_[k].joined.size();
  if (!fits) throw std::invalid_argument("snow field: a state of another shape (covers, points or kerbs)");
  for (std::size_t i = 0; i < covers.size(); ++i) covers_[i]->restore(covers[i]);
  for (std::size_t k = 0; k < joins.size(); ++k) kerbs_[k].joined = joins[k];
}

}  // namespace aquapool::render::snow
