#include "render/snow/normals.hpp"

#include <array>

namespace aquapool::render::snow {

namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitY();

// The unit normal of a × b, or nothing when the two are parallel or zero.
std::optional<Eigen::Vector3d> unit_cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d n = a.cross(b);
  const double length = n.norm();
  if (!(length > 1e-12)) return std::nullopt;
  return n / length;
}

Eigen::Vector3f finished(const std::optional<Eigen::Vector3d>& n) {
  if (!n || !n->allFinite() || (*n)[1] <= 0) return kUp.cast<float>();
  return n->cast<float>();
}

// The gradient vectors of one point to its four neighbours, where they exist.
struct Gradients {
  std::optional<Eigen::Vector3d> right, down, left, up;
};

Gradients gradients(const HeightGrid& g, std::uint32_t c, std::uint32_t r) {
  const Eigen::Vector3d p = g.point(c, r);
  Gradients d;
  if (c + 1 < g.columns) d.right = g.point(c + 1, r) - p;
  if (r + 1 < g.rows) d.down = g.point(c, r + 1) - p;
  if (c > 0) d.left = g.point(c - 1, r) - p;
  if (r > 0) d.up = g.point(c, r - 1) - p;
  return d;
}

// Each pair in the order that makes the cross product point up on a flat grid.
std::optional<Eigen::Vector3d> pair_normal(const std::optional<Eigen::Vector3d>& a,
                                           const std::optional<Eigen::Vector3d>& b) {
  if (!a || !b) return std::nullopt;
  return unit_cross(*a, *b);
}

std::optional<Eigen::Vector3d> first_pair(const Gradients& d) {
  for (const auto& n : {pair_normal(d.down, d.right), pair_normal(d.up, d.left), pair_normal(d.left, d.down),
                        pair_normal(d.right, d.up)}) {
    if (n) return n;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> paired(const Gradients& d) {
  const auto a = pair_normal(d.down, d.right);
  const auto b = pair_normal(d.up, d.left);
  if (a && b) {
    const Eigen::Vector3d sum = *a + *b;
    if (sum.norm() > 1e-12) return sum.normalized();
  }
  return first_pair(d);
}

std::vector<Eigen::Vector3f> face_normals(const HeightGrid& grid, Pattern pattern) {
  std::vector<Eigen::Vector3d> sums(grid.size(), Eigen::Vector3d::Zero());
  const std::vector<std::uint32_t> indices = triangulate(grid.columns, grid.rows, pattern);
  auto position = [&](std::uint32_t i) { return grid.point(i % grid.columns, i / grid.columns); };
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::array<std::uint32_t, 3> v{indices[t], indices[t + 1], indices[t + 2]};
    const Eigen::Vector3d p0 = position(v[0]);
    const auto n = unit_cross(position(v[1]) - p0, position(v[2]) - p0);
    if (!n) continue;
    for (std::uint32_t i : v) sums[i] += *n;
  }
  std::vector<Eigen::Vector3f> normals;
  normals.reserve(grid.size());
  for (const Eigen::Vector3d& s : sums) {
    normals.push_back(finished(s.norm() > 1e-12 ? std::optional(s.normalized()) : std::nullopt));
  }
  return normals;
}

}  // namespace

std::string_view normal_method_name(NormalMethod method) {
  switch (method) {
    case NormalMethod::Single: return "single";
    case NormalMethod::Paired: return "paired";
    case NormalMethod::Faces: return "faces";
  }
  return "paired";
}

std::optional<NormalMethod> parse_normal_method(std::string_view name) {
  for (NormalMethod m : {NormalMethod::Single, NormalMethod::Paired, NormalMethod::Faces}) {
    if (normal_method_name(m) == name) return m;
  }
  return std::nullopt;
}

std::vector<Eigen::Vector3f> vertex_normals(const HeightGrid& grid, NormalMethod method, Pattern pattern) {
  if (method == NormalMethod::Faces) return face_normals(grid, pattern);
  std::vector<Eigen::Vector3f> normals;
  normals.reserve(grid.size());
  for (std::uint32_t r = 0; r < grid.rows; ++r) {
    for (std::uint32_t c = 0; c < grid.columns; ++c) {
      const Gradients d = gradients(grid, c, r);
      normals.push_back(finished(method == NormalMethod::Single ? first_pair(d) : paired(d)));
    }
  }
  return normals;
}

}  // namespace aquapool::render::snow
