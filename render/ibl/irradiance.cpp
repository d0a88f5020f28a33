#include "render/ibl/irradiance.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "render/ibl/bright_sources.hpp"
#include "render/ibl/latlong.hpp"
#include "render/ibl/sh9.hpp"

namespace aquapool::render::ibl {

namespace {

constexpr double kPi = std::numbers::pi;

Panorama empty_map(const IrradianceSettings& settings) {
  Panorama map{settings.width, settings.width / 2, {}};
  map.rgb.assign(static_cast<std::size_t>(map.width) * map.height * 3, 0.0f);
  return map;
}

template <class PerNormal>
Panorama fill_map(const IrradianceSettings& settings, PerNormal&& irradiance_at) {
  Panorama map = empty_map(settings);
  for (std::uint32_t y = 0; y < map.height; ++y) {
    for (std::uint32_t x = 0; x < map.width; ++x) {
      const Eigen::Vector3d e = irradiance_at(texel_direction(x, y, map.width, map.height));
      float* out = &map.rgb[(static_cast<std::size_t>(y) * map.width + x) * 3];
      for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(e[c]);
    }
  }
  return map;
}

// The radiance texels as structure-of-arrays, radiance pre-multiplied by solid angle,
// so the inner loop of the brute force is five multiply-adds the compiler vectorizes.
struct WeightedTexels {
  std::uint32_t width = 0, height = 0;
  std::vector<float> x, y, z, r, g, b;
};

WeightedTexels weighted_texels(const Panorama& radiance) {
  WeightedTexels t{radiance.width, radiance.height, {}, {}, {}, {}, {}, {}};
  const std::size_t n = static_cast<std::size_t>(radiance.width) * radiance.height;
  for (auto* v : {&t.x, &t.y, &t.z, &t.r, &t.g, &t.b}) v->reserve(n);
  for (std::uint32_t py = 0; py < radiance.height; ++py) {
    const double w = texel_solid_angle(py, radiance.width, radiance.height);
    for (std::uint32_t px = 0; px < radiance.width; ++px) {
      const Eigen::Vector3d d = texel_direction(px, py, radiance.width, radiance.height);
      t.x.push_back(static_cast<float>(d.x()));
      t.y.push_back(static_cast<float>(d.y()));
      t.z.push_back(static_cast<float>(d.z()));
      t.r.push_back(static_cast<float>(w * radiance.at(px, py, 0)));
      t.g.push_back(static_cast<float>(w * radiance.at(px, py, 1)));
      t.b.push_back(static_cast<float>(w * radiance.at(px, py, 2)));
    }
  }
  return t;
}

// Sums row by row in float (vectorized) and rows in double, so a 4-megapixel map keeps
// about seven significant digits.
Eigen::Vector3d brute_irradiance(const WeightedTexels& t, const Eigen::Vector3d& n) {
  const float nx = static_cast<float>(n.x()), ny = static_cast<float>(n.y()), nz = static_cast<float>(n.z());
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::uint32_t row = 0; row < t.height; ++row) {
    const std::size_t begin = static_cast<std::size_t>(row) * t.width, end = begin + t.width;
    float sr = 0, sg = 0, sb = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const float cosine = std::max(0.0f, nx * t.x[i] + ny * t.y[i] + nz * t.z[i]);
      sr += cosine * t.r[i];
      sg += cosine * t.g[i];
      sb += cosine * t.b[i];
    }
    total += Eigen::Vector3d(sr, sg, sb);
  }
  return total;
}

Panorama brute(const Panorama& radiance, const IrradianceSettings& settings) {
  const WeightedTexels texels = weighted_texels(radiance);
  return fill_map(settings, [&](const Eigen::Vector3d& n) { return brute_irradiance(texels, n); });
}

Panorama sh9(const Panorama& radiance, const IrradianceSettings& settings) {
  const Sh9 coefficients = project_sh9(radiance);
  return fill_map(settings, [&](const Eigen::Vector3d& n) { return evaluate_sh9_irradiance(coefficients, n); });
}

Panorama sh9_lights(const Panorama& radiance, const IrradianceSettings& settings) {
  const SourceSplit split = extract_bright_sources(radiance, settings.max_lights);
  const Sh9 coefficients = project_sh9(split.residual);
  const SourceLights lights(split.sources);
  return fill_map(settings, [&](const Eigen::Vector3d& n) {
    return Eigen::Vector3d(evaluate_sh9_irradiance(coefficients, n) + lights.irradiance(n));
  });
}

// Cosine-weighted hemisphere samples around n (Malley's method) in the branchless
// orthonormal basis of Duff et al. 2017; the estimator of E is then π · mean(L).
Panorama monte_carlo(const Panorama& radiance, const IrradianceSettings& settings) {
  std::mt19937_64 rng(settings.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  return fill_map(settings, [&](const Eigen::Vector3d& n) {
    const double sign = std::copysign(1.0, n.z());
    const double a = -1.0 / (sign + n.z()), b = n.x() * n.y() * a;
    const Eigen::Vector3d t1(1 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
    const Eigen::Vector3d t2(b, sign + n.y() * n.y() * a, -n.y());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::uint32_t s = 0; s < settings.samples; ++s) {
      const double radius = std::sqrt(uniform(rng)), angle = 2 * kPi * uniform(rng);
      const double u = radius * std::cos(angle), v = radius * std::sin(angle);
      const double w = std::sqrt(std::max(0.0, 1 - u * u - v * v));
      sum += sample_bilinear(radiance, u * t1 + v * t2 + w * n);
    }
    return Eigen::Vector3d(sum * (kPi / settings.samples));
  });
}

}  // namespace

std::string_view method_name(IrradianceMethod method) {
  switch (method) {
    case IrradianceMethod::Brute: return "brute";
    case IrradianceMethod::Downsampled: return "downsampled";
    case IrradianceMethod::Sh9: return "sh9";
    case IrradianceMethod::MonteCarlo: return "monte_carlo";
    case IrradianceMethod::Sh9Lights: return "sh9_lights";
  }
  return "?";
}

IrradianceMethod parse_method(std::string_view name) {
  for (auto m : {IrradianceMethod::Brute, IrradianceMethod::Downsampled, IrradianceMethod::Sh9,
                 IrradianceMethod::MonteCarlo, IrradianceMethod::Sh9Lights}) {
    if (method_name(m) == name) return m;
  }
  throw std::invalid_argument("unknown irradiance method \"" + std::string(name) +
                              "\" (known: brute, downsampled, sh9, monte_carlo, sh9_lights)");
}

std::string settings_key(const IrradianceSettings& s) {
  std::string key = std::string(method_name(s.method)) + "-w" + std::to_string(s.width);
  if (s.method == IrradianceMethod::Downsampled) key += "-d" + std::to_string(s.downsample);
  if (s.method == IrradianceMethod::MonteCarlo) key += "-n" + std::to_string(s.samples) + "-s" + std::to_string(s.seed);
  if (s.method == IrradianceMethod::Sh9Lights) key += "-l" + std::to_string(s.max_lights);
  return key;
}

void check_settings(const IrradianceSettings& s) {
  if (s.width < 2 || s.width % 2 != 0 || s.width > kMaxIrradianceWidth) {
    throw PanoramaError("irradiance map width must be even and in 2.." + std::to_string(kMaxIrradianceWidth) +
                        ", got " + std::to_string(s.width));
  }
  if (s.method == IrradianceMethod::MonteCarlo && (s.samples < 1 || s.samples > kMaxMonteCarloSamples)) {
    throw PanoramaError("monte_carlo samples must be in 1.." + std::to_string(kMaxMonteCarloSamples) + ", got " +
                        std::to_string(s.samples));
  }
  if (s.method == IrradianceMethod::Sh9Lights && s.max_lights > kMaxSourceLights) {
    throw PanoramaError("sh9_lights max_lights must be in 0.." + std::to_string(kMaxSourceLights) + ", got " +
                        std::to_string(s.max_lights));
  }
}

Panorama compute_irradiance(const Panorama& radiance, const IrradianceSettings& settings) {
  check_settings(settings);
  check_shape(radiance, "compute_irradiance");
  switch (settings.method) {
    case IrradianceMethod::Brute: return brute(radiance, settings);
    case IrradianceMethod::Downsampled: return brute(downsample(radiance, settings.downsample), settings);
    case IrradianceMethod::Sh9: return sh9(radiance, settings);
    case IrradianceMethod::MonteCarlo: return monte_carlo(radiance, settings);
    case IrradianceMethod::Sh9Lights: return sh9_lights(radiance, settings);
  }
  return {};
}

}  // namespace aquapool::render::ibl
