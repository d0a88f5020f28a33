// The irradiance integration against closed forms, and its hard inputs: a constant
// environment, only the upper hemisphere lit, a sun pixel, NaN/Inf/negative texels,
// the poles and the φ = ±π seam; then real panoramas, broken files and the disk cache.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <stb/stb_image_write.h>

#include "render/ibl/irradiance.hpp"
#include "render/ibl/irradiance_cache.hpp"
#include "render/ibl/latlong.hpp"
#include "render/ibl/panorama.hpp"
#include "render/ibl/sh9.hpp"

namespace aquapool::render::ibl {
namespace {

constexpr double kPi = std::numbers::pi;
const std::filesystem::path kWorlds = "/usr/share/blender/datafiles/studiolights/world";

Panorama filled(std::uint32_t width, float r, float g, float b) {
  Panorama p{width, width / 2, {}};
  for (std::size_t i = 0; i < static_cast<std::size_t>(width) * (width / 2); ++i) p.rgb.insert(p.rgb.end(), {r, g, b});
  return p;
}

float& texel(Panorama& p, std::uint32_t x, std::uint32_t y, std::uint32_t c) {
  return p.rgb[(static_cast<std::size_t>(y) * p.width + x) * 3 + c];
}

std::vector<IrradianceSettings> every_method(std::uint32_t width) {
  return {{IrradianceMethod::Brute, width, 4, 256, 1}, {IrradianceMethod::Downsampled, width, 4, 256, 1},
          {IrradianceMethod::Sh9, width, 4, 256, 1}, {IrradianceMethod::MonteCarlo, width, 4, 64, 1},
          {IrradianceMethod::Sh9Lights, width, 4, 256, 1, 64}};
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("aqp-lit-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(IblTest, TexelSolidAnglesSumToTheSphere) {
  double sum = 0;
  for (std::uint32_t y = 0; y < 32; ++y) sum += 64 * texel_solid_angle(y, 64, 32);
  EXPECT_NEAR(sum, 4 * kPi, 1e-12);
}

TEST(IblTest, ConstantEnvironmentGivesPiTimesRadianceForEveryNormalAndMethod) {
  const Panorama radiance = filled(256, 1.0f, 2.0f, 0.5f);
  for (const auto& settings : every_method(32)) {
    const Panorama map = compute_irradiance(radiance, settings);
    for (std::uint32_t y = 0; y < map.height; ++y) {
      for (std::uint32_t x = 0; x < map.width; ++x) {
        for (std::uint32_t c = 0; c < 3; ++c) {
          // The down-sampled map integrates a 4× coarser grid of directions; sh9_lights
          // turns this even sky into lights as wide as its 16-texel blocks (22° here),
          // where its small-cap horizon expansion is good to O(α²).
          const bool coarse = settings.method == IrradianceMethod::Downsampled ||
                              settings.method == IrradianceMethod::Sh9Lights;
          const double tolerance = coarse ? 1e-3 : 2e-4;
          const double expected = kPi * radiance.at(0, 0, c);
          ASSERT_NEAR(map.at(x, y, c), expected, tolerance * expected) << method_name(settings.method) << " at " << x << "," << y;
        }
      }
    }
  }
}

// Radiance 1 above the horizon, 0 below: E = π (1 + cos α) / 2 for a normal α from +y.
// That irradiance lies in SH bands 0 and 1 only, so SH9 must match it too.
TEST(IblTest, UpperHemisphereLitMatchesTheClosedForm) {
  Panorama radiance = filled(256, 0, 0, 0);
  for (std::uint32_t y = 0; y < radiance.height / 2; ++y) {
    for (std::uint32_t x = 0; x < radiance.width; ++x) {
      for (std::uint32_t c = 0; c < 3; ++c) texel(radiance, x, y, c) = 1.0f;
    }
  }
  for (auto settings : every_method(32)) {
    // 1024 samples: the estimator's standard deviation is at most π/(2·32), so 0.08 π
    // is five of them.
    settings.samples = 1024;
    const double tolerance = settings.method == IrradianceMethod::MonteCarlo ? 0.08 : 5e-3;
    const Panorama map = compute_irradiance(radiance, settings);
    for (std::uint32_t y = 0; y < map.height; ++y) {
      const double expected = kPi * (1 + texel_direction(0, y, map.width, map.height).y()) / 2;
      for (std::uint32_t x = 0; x < map.width; ++x) {
        ASSERT_NEAR(map.at(x, y, 1), expected, tolerance * kPi) << method_name(settings.method) << " row " << y;
      }
    }
  }
}

// A sun 10⁵ times brighter than the sky in one texel: SH9 rings below zero on the far
// side; the evaluation clamps there (and says so), and no method gives a negative value.
TEST(IblTest, SunPixelNeverGivesNegativeIrradiance) {
  Panorama radiance = filled(128, 1, 1, 1);
  const std::uint32_t sun_x = 40, sun_y = 20;
  for (std::uint32_t c = 0; c < 3; ++c) texel(radiance, sun_x, sun_y, c) = 1e5f;
  // The band-limited clamped cosine of a point source is negative where the cosine to it
  // is about −0.53; the sun's power (about 210) outweighs the sky's π there.
  const Sh9 coefficients = project_sh9(radiance);
  std::size_t clamped_normals = 0;
  for (std::uint32_t y = 0; y < 32; ++y) {
    for (std::uint32_t x = 0; x < 64; ++x) {
      bool clamped = false;
      const Eigen::Vector3d e = evaluate_sh9_irradiance(coefficients, texel_direction(x, y, 64, 32), &clamped);
      ASSERT_GE(e.minCoeff(), 0.0);
      clamped_normals += clamped ? 1 : 0;
    }
  }
  EXPECT_GT(clamped_normals, 0u);
  for (const auto& settings : every_method(32)) {
    const Panorama map = compute_irradiance(radiance, settings);
    for (float v : map.rgb) ASSERT_TRUE(std::isfinite(v) && v >= 0) << method_name(settings.method);
  }
}

TEST(IblTest, NanInfAndNegativeTexelsAreReplacedAndCounted) {
  Panorama p = filled(8, 1, 1, 1);
  p.rgb[0] = std::nanf("");
  p.rgb[1] = std::numeric_limits<float>::infinity();
  p.rgb[2] = -std::numeric_limits<float>::infinity();
  p.rgb[3] = -2.0f;
  const SanitizeReport report = sanitize(p);
  EXPECT_EQ(report.nan, 1u);
  EXPECT_EQ(report.positive_inf, 1u);
  EXPECT_EQ(report.negative, 2u);
  EXPECT_EQ(p.rgb[0], 0.0f);
  EXPECT_EQ(p.rgb[1], kMaxRadiance);
  EXPECT_EQ(p.rgb[2], 0.0f);
  EXPECT_EQ(p.rgb[3], 0.0f);
  for (const auto& settings : every_method(8)) {
    for (float v : compute_irradiance(p, settings).rgb) ASSERT_TRUE(std::isfinite(v) && v >= 0);
  }
}

// A lopsided environment (bright towards +x, a gradient in y) so that any seam or pole
// discontinuity in the lookup would show.
Panorama lopsided() {
  Panorama p = filled(128, 0, 0, 0);
  for (std::uint32_t y = 0; y < p.height; ++y) {
    for (std::uint32_t x = 0; x < p.width; ++x) {
      const Eigen::Vector3d d = texel_direction(x, y, p.width, p.height);
      for (std::uint32_t c = 0; c < 3; ++c) texel(p, x, y, c) = static_cast<float>(1 + d.x() + 0.5 * d.y() + 0.3 * c);
    }
  }
  return p;
}

TEST(IblTest, LookupIsContinuousAcrossTheSeamAndAtThePoles) {
  const Panorama map = compute_irradiance(lopsided(), {IrradianceMethod::Sh9, 32, 4, 256, 1});
  const auto at = [](double theta, double phi) {
    return Eigen::Vector3d(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
  };
  for (double theta : {0.3, 1.0, 1.6, 2.8}) {
    const Eigen::Vector3d left = sample_bilinear(map, at(theta, kPi - 1e-6));
    const Eigen::Vector3d right = sample_bilinear(map, at(theta, -kPi + 1e-6));
    EXPECT_LT((left - right).norm(), 1e-4 * left.norm()) << "theta " << theta;
  }
  for (double theta : {1e-6, kPi - 1e-6}) {
    const Eigen::Vector3d first = sample_bilinear(map, at(theta, 0));
    for (double phi : {1.0, 2.0, -2.5}) {
      // Within half a texel of the pole the lookup blends to the pole value, so every φ
      // meets there.
      EXPECT_LT((sample_bilinear(map, at(theta, phi)) - first).norm(), 1e-4 * first.norm()) << theta << " " << phi;
    }
  }
  EXPECT_TRUE(sample_bilinear(map, Eigen::Vector3d::Zero()).allFinite());
}

TEST(IblTest, RealBlenderPanoramasLoadAsTwoToOneAndFinite) {
  for (const char* name : {"city.exr", "forest.exr", "night.exr"}) {
    SanitizeReport report;
    const Panorama p = load_panorama(kWorlds / name, &report);
    EXPECT_EQ(p.width, 2 * p.height) << name;
    EXPECT_GE(p.height, 64u) << name;
    for (float v : p.rgb) ASSERT_TRUE(std::isfinite(v) && v >= 0) << name;
  }
}

TEST(IblTest, BrokenFilesGetAnErrorNamingTheFileAndTheProblem) {
  const auto dir = temp_dir("broken");
  const auto expect_error = [](const std::filesystem::path& path, const std::string& part) {
    try {
      load_panorama(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const PanoramaError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path.string()), std::string::npos) << message;
      EXPECT_NE(message.find(part), std::string::npos) << message;
    }
  };
  expect_error(dir / "missing.exr", "cannot open");
  std::ofstream(dir / "text.exr") << "this is not an image";
  expect_error(dir / "text.exr", "neither an OpenEXR nor a Radiance HDR");
  {
    std::ifstream in(kWorlds / "city.exr", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(dir / "truncated.exr", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 3));
  }
  expect_error(dir / "truncated.exr", "OpenEXR");
  std::vector<float> square(10 * 10 * 3, 1.0f);
  ASSERT_NE(stbi_write_hdr((dir / "square.hdr").c_str(), 10, 10, 3, square.data()), 0);
  expect_error(dir / "square.hdr", "not a latitude-longitude panorama");
  std::vector<float> wide(16 * 8 * 3, 0.5f);
  ASSERT_NE(stbi_write_hdr((dir / "wide.hdr").c_str(), 16, 8, 3, wide.data()), 0);
  const Panorama hdr = load_panorama(dir / "wide.hdr");
  EXPECT_EQ(hdr.width, 16u);
  EXPECT_NEAR(hdr.at(3, 3, 0), 0.5f, 0.01f);
  std::filesystem::remove_all(dir);
}

// The bytes pinned literally: header, then rows bottom to top, little-endian floats.
TEST(IblTest, PfmHasTheDocumentedBytes) {
  const auto dir = temp_dir("pfm");
  Panorama p = filled(4, 0, 0, 0);  // 4 × 2: the top row stays black
  for (std::uint32_t x = 0; x < 4; ++x) {
    for (std::uint32_t c = 0; c < 3; ++c) texel(p, x, 1, c) = x == 0 ? 1.0f : x == 1 ? 0.5f : 0.0f;
  }
  texel(p, 3, 1, 0) = 65504.0f;
  texel(p, 3, 1, 1) = 2.0f;
  texel(p, 3, 1, 2) = 0.25f;
  write_pfm(p, dir / "map.pfm");
  std::ifstream in(dir / "map.pfm", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const std::string one(std::string("\x00\x00\x80\x3f", 4)), half(std::string("\x00\x00\x00\x3f", 4));
  const std::string zero(4, '\0');
  std::string expected = "PF\n4 2\n-1.0\n";
  expected += one + one + one + half + half + half + zero + zero + zero;  // the bottom row first
  expected += std::string("\x00\xe0\x7f\x47\x00\x00\x00\x40\x00\x00\x80\x3e", 12);
  for (int i = 0; i < 12; ++i) expected += zero;  // then the top row
  EXPECT_EQ(bytes, expected);
  std::filesystem::remove_all(dir);
}

TEST(IblTest, ImpossibleSettingsAreRejected) {
  const Panorama p = filled(16, 1, 1, 1);
  EXPECT_THROW(compute_irradiance(p, {IrradianceMethod::Sh9, 7, 4, 1, 1}), PanoramaError);
  EXPECT_THROW(compute_irradiance(p, {IrradianceMethod::Sh9, 0, 4, 1, 1}), PanoramaError);
  EXPECT_THROW(compute_irradiance(p, {IrradianceMethod::Downsampled, 8, 3, 1, 1}), PanoramaError);
  EXPECT_THROW(compute_irradiance(p, {IrradianceMethod::MonteCarlo, 8, 4, 0, 1}), PanoramaError);
  EXPECT_THROW(compute_irradiance(p, {IrradianceMethod::Sh9Lights, 8, 4, 1, 1, kMaxSourceLights + 1}), PanoramaError);
  EXPECT_THROW(parse_method("exact"), std::invalid_argument);
  Panorama square{8, 8, std::vector<float>(8 * 8 * 3, 1.0f)};
  EXPECT_THROW(compute_irradiance(square, {}), PanoramaError);
}

TEST(IblTest, DiskCacheHitsByContentAndMissesOnOtherSettingsOrACorruptEntry) {
  const auto dir = temp_dir("cache");
  const auto panorama = dir / "studio-copy.exr";
  std::filesystem::copy_file(kWorlds / "studio.exr", panorama);
  const IrradianceSettings sh9{IrradianceMethod::Sh9, 16, 4, 1, 1};
  const auto first = cached_irradiance(panorama, sh9, dir / "cache");
  EXPECT_EQ(first.outcome, CacheOutcome::Miss);
  const std::uint64_t loads = panorama_load_count();
  const auto second = cached_irradiance(panorama, sh9, dir / "cache");
  EXPECT_EQ(second.outcome, CacheOutcome::Hit);
  EXPECT_EQ(panorama_load_count(), loads);  // a hit decodes nothing
  EXPECT_EQ(second.map.rgb, first.map.rgb);
  EXPECT_EQ(cache_key(panorama, sh9), cache_key(kWorlds / "studio.exr", sh9));
  EXPECT_EQ(cached_irradiance(panorama, {IrradianceMethod::Sh9, 32, 4, 1, 1}, dir / "cache").outcome, CacheOutcome::Miss);
  EXPECT_EQ(cached_irradiance(panorama, {IrradianceMethod::Downsampled, 16, 4, 1, 1}, dir / "cache").outcome,
            CacheOutcome::Miss);
  std::filesystem::resize_file(first.file, 20);
  EXPECT_EQ(cached_irradiance(panorama, sh9, dir / "cache").outcome, CacheOutcome::Miss);
  EXPECT_EQ(cached_irradiance(panorama, sh9, dir / "cache").outcome, CacheOutcome::Hit);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aquapool::render::ibl
