#include "render/ibl/irradiance_cache.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace aquapool::render::ibl {

namespace {

constexpr std::array<char, 8> kMagic{'A', 'Q', 'I', 'R', 'R', 'M', '0', '1'};

bool read_entry(const std::filesystem::path& file, const IrradianceSettings& settings, Panorama& map) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::array<char, 8> magic{};
  std::uint32_t size[2] = {0, 0};
  in.read(magic.data(), magic.size());
  in.read(reinterpret_cast<char*>(size), sizeof size);
  if (!in || magic != kMagic || size[0] != settings.width || size[1] != settings.width / 2) return false;
  map = Panorama{size[0], size[1], {}};
  map.rgb.resize(static_cast<std::size_t>(size[0]) * size[1] * 3);
  in.read(reinterpret_cast<char*>(map.rgb.data()), static_cast<std::streamsize>(map.rgb.size() * sizeof(float)));
  if (!in || in.peek() != std::ifstream::traits_type::eof()) return false;
  for (float v : map.rgb) {
    if (!std::isfinite(v) || v < 0) return false;
  }
  return true;
}

void write_entry(const std::filesystem::path& file, const Panorama& map) {
  const std::uint32_t size[2] = {map.width, map.height};
  std::string bytes(kMagic.data(), kMagic.size());
  bytes.append(reinterpret_cast<const char*>(size), sizeof size);
  bytes.append(reinterpret_cast<const char*>(map.rgb.data()), map.rgb.size() * sizeof(float));
  store_cache_file(file, bytes);
}

}  // namespace

void store_cache_file(const std::filesystem::path& file, const std::string& bytes) {
  const std::filesystem::path temp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw PanoramaError(temp.string() + ": cannot write the irradiance cache entry");
  }
  std::error_code error;
  std::filesystem::rename(temp, file, error);
  if (error) throw PanoramaError(file.string() + ": cannot store the irradiance cache entry: " + error.message());
}

std::uint64_t content_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw PanoramaError(file.string() + ": cannot open");
  std::uint64_t hash = 14695981039346656037ull;
  std::array<char, 65536> buffer{};
  while (in) {
    in.read(buffer.data(), buffer.size());
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      hash ^= static_cast<unsigned char>(buffer[static_cast<std::size_t>(i)]);
      hash *= 1099511628211ull;
    }
  }
  return hash;
}

std::string cache_key(const std::filesystem::path& panorama_file, const IrradianceSettings& settings) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(content_hash(panorama_file)));
  return std::string(hex) + "-" + settings_key(settings);
}

CachedIrradiance cached_irradiance(const std::filesystem::path& panorama_file, const IrradianceSettings& settings,
                                   const std::filesystem::path& cache_dir) {
  check_settings(settings);
  CachedIrradiance result;
  result.file = cache_dir / (cache_key(panorama_file, settings) + ".irr");
  if (read_entry(result.file, settings, result.map)) {
    result.outcome = CacheOutcome::Hit;
    return result;
  }
  result.map = compute_irradiance(load_panorama(panorama_file), settings);
  create_cache_dir(cache_dir);
  write_entry(result.file, result.map);
  return result;
}

void create_cache_dir(const std::filesystem::path& cache_dir) {
  std::error_code error;
  std::filesystem::create_directories(cache_dir, error);
  if (error) throw PanoramaError(cache_dir.string() + ": cannot create the irradiance cache: " + error.message());
}

std::filesystem::path default_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "aquapool/irradiance";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache/aquapool/irradiance";
  return ".aquapool-cache/irradiance";
}

}  // namespace aquapool::render::ibl
