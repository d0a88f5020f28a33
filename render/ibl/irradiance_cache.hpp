#pragma once
// Irradiance maps cached on disk, keyed by the panorama file's content (FNV-1a 64 of its
// bytes, so a renamed copy hits and an edited file misses), the method and its
// settings (settings_key). A cache file that is unreadable, truncated or of another
// size is treated as a miss and rewritten; writes go to a temporary file renamed into
// place, so concurrent render nodes never read half a map.

#include <cstdint>
#include <filesystem>
#include <string>

#include "render/ibl/irradiance.hpp"
#include "render/ibl/panorama.hpp"

namespace aquapool::render::ibl {

enum class CacheOutcome { Hit, Miss };

struct CachedIrradiance {
  Panorama map;
  CacheOutcome outcome = CacheOutcome::Miss;
  std::filesystem::path file;  // the cache entry
};

std::uint64_t content_hash(const std::filesystem::path& file);  // throws PanoramaError
std::string cache_key(const std::filesystem::path& panorama_file, const IrradianceSettings& settings);

// Loads the map from `cache_dir` or computes it from the panorama (load_panorama) and
// stores it. Throws PanoramaError for the panorama or the settings, and for a cache
// directory that cannot be created or written.
CachedIrradiance cached_irradiance(const std::filesystem::path& panorama_file, const IrradianceSettings& settings,
                                   const std::filesystem::path& cache_dir);

// Writes `bytes` to a temporary file beside `file` and renames it into place, so a
// reader sees the old entry or the new one, never half of one. Throws PanoramaError.
void store_cache_file(const std::filesystem::path& file, const std::string& bytes);

// Creates the cache directory if missing. Throws PanoramaError.
void create_cache_dir(const std::filesystem::path& cache_dir);

// $XDG_CACHE_HOME/aquapool/irradiance, else $HOME/.cache/aquapool/irradiance, else
// ./.aquapool-cache/irradiance.
std::filesystem::path default_cache_dir();

}  // namespace aquapool::render::ibl
