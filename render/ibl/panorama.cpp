#include "render/ibl/panorama.hpp"

#include <bit>

#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <string>

#include <ImfArray.h>
#include <ImfRgbaFile.h>
#include <stb/stb_image.h>

#include "render/ibl/latlong.hpp"

namespace aquapool::render::ibl {

namespace {

std::atomic<std::uint64_t> g_loads{0};

enum class Format { Exr, RadianceHdr, Unknown };

Format sniff(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PanoramaError(path.string() + ": cannot open");
  std::array<char, 10> head{};
  in.read(head.data(), head.size());
  const std::string text(head.data(), static_cast<std::size_t>(in.gcount()));
  if (text.size() >= 4 && text.compare(0, 4, "\x76\x2f\x31\x01") == 0) return Format::Exr;
  if (text.rfind("#?RADIANCE", 0) == 0 || text.rfind("#?RGBE", 0) == 0) return Format::RadianceHdr;
  return Format::Unknown;
}

void check_size(const std::filesystem::path& path, long width, long height) {
  if (width <= 0 || height <= 0 || width > kMaxPanoramaWidth) {
    throw PanoramaError(path.string() + ": size " + std::to_string(width) + "x" + std::to_string(height) +
                        " is outside 1.." + std::to_string(kMaxPanoramaWidth) + " pixels wide");
  }
}

Panorama read_exr(const std::filesystem::path& path) {
  try {
    Imf::RgbaInputFile file(path.c_str());
    const Imath::Box2i window = file.dataWindow();
    const long width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
    check_size(path, width, height);
    Imf::Array2D<Imf::Rgba> pixels(height, width);
    file.setFrameBuffer(&pixels[0][0] - window.min.x - window.min.y * width, 1, static_cast<std::size_t>(width));
    file.readPixels(window.min.y, window.max.y);
    Panorama p{static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height), {}};
    p.rgb.reserve(static_cast<std::size_t>(width * height * 3));
    for (long y = 0; y < height; ++y) {
      for (long x = 0; x < width; ++x) {
        const Imf::Rgba& px = pixels[y][x];
        p.rgb.insert(p.rgb.end(), {float(px.r), float(px.g), float(px.b)});
      }
    }
    return p;
  } catch (const PanoramaError&) {
    throw;
  } catch (const std::exception& e) {
    throw PanoramaError(path.string() + ": OpenEXR: " + e.what());
  }
}

Panorama read_hdr(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  const std::unique_ptr<float, decltype(&stbi_image_free)> data(stbi_loadf(path.c_str(), &w, &h, &channels, 3),
                                                                 &stbi_image_free);
  if (!data) throw PanoramaError(path.string() + ": Radiance HDR: " + stbi_failure_reason());
  check_size(path, w, h);
  Panorama p{static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h), {}};
  p.rgb.assign(data.get(), data.get() + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  return p;
}

}  // namespace

SanitizeReport sanitize(Panorama& panorama) {
  SanitizeReport report;
  for (float& value : panorama.rgb) {
    if (std::isnan(value)) {
      ++report.nan;
      value = 0;
    } else if (value < 0) {
      ++report.negative;
      value = 0;
    } else if (std::isinf(value)) {
      ++report.positive_inf;
      value = kMaxRadiance;
    }
  }
  return report;
}

void check_shape(const Panorama& panorama, const std::string& what) {
  const std::string size = std::to_string(panorama.width) + "x" + std::to_string(panorama.height);
  if (panorama.height < 2 || panorama.width != 2 * panorama.height) {
    throw PanoramaError(what + ": " + size + " is not a latitude-longitude panorama (width must be 2 x height, height >= 2)");
  }
  if (panorama.rgb.size() != static_cast<std::size_t>(panorama.width) * panorama.height * 3) {
    throw PanoramaError(what + ": " + size + " holds " + std::to_string(panorama.rgb.size()) + " floats, not 3 a pixel");
  }
}

Panorama load_panorama(const std::filesystem::path& path, SanitizeReport* report) {
  Panorama p;
  switch (sniff(path)) {
    case Format::Exr: p = read_exr(path); break;
    case Format::RadianceHdr: p = read_hdr(path); break;
    case Format::Unknown:
      throw PanoramaError(path.string() + ": neither an OpenEXR nor a Radiance HDR file (magic bytes)");
  }
  check_shape(p, path.string());
  const SanitizeReport replaced = sanitize(p);
  if (report) *report = replaced;
  ++g_loads;
  return p;
}

void write_pfm(const Panorama& panorama, const std::filesystem::path& path) {
  check_shape(panorama, path.string());
  // "PF", the size, and a negative scale for little-endian floats; rows bottom to top.
  std::string bytes = "PF\n" + std::to_string(panorama.width) + " " + std::to_string(panorama.height) + "\n-1.0\n";
  bytes.reserve(bytes.size() + panorama.rgb.size() * 4);
  for (std::uint32_t row = panorama.height; row-- > 0;) {
    for (std::uint32_t i = 0; i < panorama.width * 3; ++i) {
      const auto bits = std::bit_cast<std::uint32_t>(panorama.rgb[static_cast<std::size_t>(row) * panorama.width * 3 + i]);
      for (int shift = 0; shift < 32; shift += 8) bytes.push_back(static_cast<char>((bits >> shift) & 0xffu));
    }
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw PanoramaError(path.string() + ": cannot write the PFM file");
}

std::uint64_t panorama_load_count() { return g_loads.load(); }

Panorama downsample(const Panorama& panorama, std::uint32_t factor) {
  check_shape(panorama, "downsample");
  if (factor == 0 || panorama.height % factor != 0) {
    throw PanoramaError("downsample: factor " + std::to_string(factor) + " must be >= 1 and divide the height " +
                        std::to_string(panorama.height));
  }
  Panorama out{panorama.width / factor, panorama.height / factor, {}};
  out.rgb.assign(static_cast<std::size_t>(out.width) * out.height * 3, 0.0f);
  for (std::uint32_t by = 0; by < out.height; ++by) {
    for (std::uint32_t bx = 0; bx < out.width; ++bx) {
      std::array<double, 3> sum{};
      double weight = 0;
      for (std::uint32_t y = by * factor; y < (by + 1) * factor; ++y) {
        const double w = texel_solid_angle(y, panorama.width, panorama.height);
        for (std::uint32_t x = bx * factor; x < (bx + 1) * factor; ++x) {
          for (std::uint32_t c = 0; c < 3; ++c) sum[c] += w * panorama.at(x, y, c);
          weight += w;
        }
      }
      for (std::uint32_t c = 0; c < 3; ++c) {
        out.rgb[(static_cast<std::size_t>(by) * out.width + bx) * 3 + c] = static_cast<float>(sum[c] / weight);
      }
    }
  }
  return out;
}

}  // namespace aquapool::render::ibl
