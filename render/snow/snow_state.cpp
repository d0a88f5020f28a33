#include "render/snow/snow_state.hpp"

#include <cmath>
#include <utility>

#include "protocol/byte_io.hpp"
#include "render/checkpoint.hpp"

namespace aquapool::render::snow {

namespace {

constexpr std::size_t kFlakeSize = 16;

std::string number(double v) { return std::to_string(v); }

// Reads fields under one path and turns the reader's first failure into a
// CheckpointError naming that field.
class StateReader {
 public:
  StateReader(std::span<const std::byte> bytes, std::string path) : r_(bytes), path_(std::move(path)) {}

  template <typename T>
  T integer(const std::string& field) {
    const T v = r_.integer<T>(field);
    check(field);
    return v;
  }
  float f32(const std::string& field) {
    const float v = r_.f32(field);
    check(field);
    return v;
  }
  std::uint32_t count(const std::string& field, std::size_t item_size) {
    const auto n = r_.count(field, item_size);
    check(field);
    return n;
  }
  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw CheckpointError(path_ + "." + field, message);
  }
  void finish() const {
    if (r_.remaining() != 0) fail("end", std::to_string(r_.remaining()) + " bytes after the last kerb");
  }

 private:
  protocol::ByteReader r_;
  std::string path_;

  void check(const std::string& field) const {
    if (!r_.ok()) fail(field, "cut short: " + r_.failure());
  }
};

FlakeState read_flakes(StateReader& r) {
  FlakeState s;
  s.tick = r.integer<std::uint64_t>("tick");
  s.landed = r.integer<std::uint64_t>("landed");
  s.missed = r.integer<std::uint64_t>("missed");
  const auto n = r.count("flakes", kFlakeSize);
  if (n > kMaxFlakes) r.fail("flakes", std::to_string(n) + " flakes, more than " + std::to_string(kMaxFlakes));
  s.flakes.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    Flake& f = s.flakes[i];
    const std::string at = "flakes[" + std::to_string(i) + "]";
    for (float* v : {&f.x, &f.y, &f.z, &f.phase}) {
      *v = r.f32(at);
      if (!std::isfinite(*v)) r.fail(at, "a coordinate is " + number(*v) + ", not finite");
    }
  }
  return s;
}

CoverState read_cover(StateReader& r, const SnowCover& cover, const std::string& at) {
  const auto columns = r.integer<std::uint32_t>(at + ".columns");
  const auto rows = r.integer<std::uint32_t>(at + ".rows");
  if (columns != cover.columns() || rows != cover.rows()) {
    r.fail(at, "the checkpoint's cover is " + std::to_string(columns) + "×" + std::to_string(rows) +
                   " points, the scene's \"" + cover.spec().name + "\" is " + std::to_string(cover.columns()) + "×" +
                   std::to_string(cover.rows()));
  }
  const std::size_t points = static_cast<std::size_t>(columns) * rows;
  CoverState s;
  s.depth.resize(points);
  s.limit.resize(points);
  for (auto* values : {&s.depth, &s.limit}) {
    const std::string name = at + (values == &s.depth ? ".depth" : ".limit");
    for (std::size_t p = 0; p < points; ++p) (*values)[p] = r.f32(name);
  }
  for (std::size_t p = 0; p < points; ++p) {
    const float d = s.depth[p], l = s.limit[p];
    if (!(l >= 0 && l <= cover.max_depth())) {
      r.fail(at + ".limit[" + std::to_string(p) + "]",
             number(l) + " is outside [0, " + number(cover.max_depth()) + "], the cover's maximum");
    }
    if (!(d >= 0)) r.fail(at + ".depth[" + std::to_string(p) + "]", number(d) + " is below 0 or not a number");
    if (d > l) r.fail(at + ".depth[" + std::to_string(p) + "]", number(d) + " is above " + number(l) + ", its limit");
  }
  return s;
}

}  // namespace

std::vector<std::byte> encode_snow_state(const FlakeSystem& flakes, const SnowField& field) {
  std::vector<std::byte> out;
  std::size_t points = 0;
  for (std::size_t i = 0; i < field.cover_count(); ++i) points += field.cover(i).columns() * field.cover(i).rows();
  out.reserve(64 + flakes.flakes().size() * kFlakeSize + points * 8 + field.kerb_count() * 256);
  protocol::ByteWriter w(out);
  w.integer(flakes.tick());
  w.integer(flakes.landed());
  w.integer(flakes.missed());
  w.integer(static_cast<std::uint32_t>(flakes.flakes().size()));
  for (const Flake& f : flakes.flakes()) {
    w.f32(f.x);
    w.f32(f.y);
    w.f32(f.z);
    w.f32(f.phase);
  }
  w.integer(static_cast<std::uint32_t>(field.cover_count()));
  for (std::size_t i = 0; i < field.cover_count(); ++i) {
    const SnowCover& c = field.cover(i);
    const std::size_t n = static_cast<std::size_t>(c.columns()) * c.rows();
    w.integer(c.columns());
    w.integer(c.rows());
    for (std::size_t p = 0; p < n; ++p) w.f32(c.depth(p));
    for (std::size_t p = 0; p < n; ++p) w.f32(c.limit(p));
  }
  w.integer(static_cast<std::uint32_t>(field.kerb_count()));
  for (std::size_t k = 0; k < field.kerb_count(); ++k) {
    w.integer(static_cast<std::uint32_t>(field.kerb_length(k)));
    for (std::size_t p = 0; p < field.kerb_length(k); ++p) w.integer(static_cast<std::uint8_t>(field.joined(k, p) ? 1 : 0));
  }
  return out;
}

SnowState decode_snow_state(std::span<const std::byte> bytes, const SnowField& field, const std::string& path) {
  StateReader r(bytes, path);
  SnowState s;
  s.flakes = read_flakes(r);
  const auto covers = r.integer<std::uint32_t>("covers");
  if (covers != field.cover_count()) {
    r.fail("covers", "the checkpoint has " + std::to_string(covers) + " covers, the scene " +
                         std::to_string(field.cover_count()));
  }
  for (std::size_t i = 0; i < covers; ++i) {
    s.covers.push_back(read_cover(r, field.cover(i), "covers[" + std::to_string(i) + "]"));
  }
  const auto kerbs = r.integer<std::uint32_t>("kerbs");
  if (kerbs != field.kerb_count()) {
    r.fail("kerbs", "the checkpoint has " + std::to_string(kerbs) + " kerbs, the scene " +
                        std::to_string(field.kerb_count()));
  }
  for (std::size_t k = 0; k < kerbs; ++k) {
    const std::string at = "kerbs[" + std::to_string(k) + "]";
    const auto points = r.integer<std::uint32_t>(at + ".points");
    if (points != field.kerb_length(k)) {
      r.fail(at + ".points", "the checkpoint's kerb has " + std::to_string(points) + " points, the scene's " +
                                 std::to_string(field.kerb_length(k)));
    }
    std::vector<bool> joined(points);
    for (std::size_t p = 0; p < points; ++p) {
      const auto flag = r.integer<std::uint8_t>(at + ".joined");
      if (flag > 1) r.fail(at + ".joined[" + std::to_string(p) + "]", std::to_string(flag) + " is neither 0 nor 1");
      joined[p] = flag == 1;
    }
    s.joins.push_back(std::move(joined));
  }
  r.finish();
  return s;
}

void apply_snow_state(SnowState state, FlakeSystem& flakes, SnowField& field) {
  field.restore(state.covers, state.joins);
  flakes.restore(std::move(state.flakes));
}

}  // namespace aquapool::render::snow
