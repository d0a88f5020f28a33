#include "render/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

#include "pools/crc32c.hpp"
#include "protocol/byte_io.hpp"

namespace aquapool::render {

namespace {

constexpr std::array<std::byte, 4> kMagic{std::byte{'A'}, std::byte{'Q'}, std::byte{'C'}, std::byte{'K'}};
constexpr std::size_t kFrameSize = 16;         // magic, format, length, checksum
constexpr std::size_t kMaxName = 1024;         // scene names and effect paths
constexpr std::size_t kMinSectionSize = 2 + 2 + 8 + 4;

std::string hex(std::uint64_t value) {
  char text[19];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash) {
  for (const char c : bytes) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

void throw_if_failed(const protocol::ByteReader& reader) {
  if (!reader.ok()) throw CheckpointError("length", "cut short: " + reader.failure());
}

}  // namespace

std::vector<std::byte> encode_checkpoint(const Checkpoint& c) {
  std::vector<std::byte> body;
  std::size_t state_bytes = 0;
  for (const auto& s : c.sections) state_bytes += s.state.size();
  body.reserve(256 + state_bytes);
  protocol::ByteWriter w(body);
  w.string(c.scene);
  w.integer(c.parameters);
  w.integer(c.tick);
  w.integer(static_cast<std::uint32_t>(c.sections.size()));
  for (const auto& s : c.sections) {
    w.string(s.path);
    w.string(s.type);
    w.integer(s.seed);
    w.blob(s.state);
  }
  std::vector<std::byte> out;
  out.reserve(kFrameSize + body.size());
  protocol::ByteWriter frame(out);
  frame.raw(kMagic);
  frame.integer(kCheckpointFormat);
  frame.integer(static_cast<std::uint32_t>(body.size()));
  frame.integer(pools::crc32c(body));
  frame.raw(body);
  return out;
}

Checkpoint decode_checkpoint(std::span<const std::byte> bytes) {
  if (std::all_of(bytes.begin(), bytes.end(), [](std::byte b) { return b == std::byte{0}; })) {
    throw CheckpointError("empty", "no checkpoint has been written (" + std::to_string(bytes.size()) + " zero bytes)");
  }
  if (bytes.size() < kFrameSize) {
    throw CheckpointError("length", std::to_string(bytes.size()) + " bytes, shorter than the " +
                                        std::to_string(kFrameSize) + "-byte header");
  }
  if (!std::equal(kMagic.begin(), kMagic.end(), bytes.begin())) {
    throw CheckpointError("magic", "not a checkpoint (the first 4 bytes are not \"AQCK\")");
  }
  protocol::ByteReader header(bytes.subspan(kMagic.size()));
  const auto format = header.integer<std::uint32_t>("format");
  const auto length = header.integer<std::uint32_t>("length");
  const auto checksum = header.integer<std::uint32_t>("checksum");
  if (format != kCheckpointFormat) {
    throw CheckpointError("format", "the checkpoint is format " + std::to_string(format) + ", this build reads format " +
                                        std::to_string(kCheckpointFormat));
  }
  if (length > bytes.size() - kFrameSize) {
    throw CheckpointError("length", "the header gives a body of " + std::to_string(length) + " bytes, " +
                                        std::to_string(bytes.size() - kFrameSize) + " follow it (truncated)");
  }
  const auto body = bytes.subspan(kFrameSize, length);
  if (const auto actual = pools::crc32c(body); actual != checksum) {
    throw CheckpointError("checksum", "the body's crc32c is " + hex(actual) + ", the header says " + hex(checksum) +
                                          " (corrupt)");
  }
  protocol::ByteReader r(body);
  Checkpoint c;
  c.scene = r.string("scene", kMaxName);
  c.parameters = r.integer<std::uint64_t>("parameters");
  c.tick = r.integer<std::uint64_t>("tick");
  const auto n = r.count("sections", kMinSectionSize);
  throw_if_failed(r);
  for (std::uint32_t i = 0; i < n; ++i) {
    CheckpointSection s;
    s.path = r.string("section path", kMaxName);
    s.type = r.string("section type", kMaxName);
    s.seed = r.integer<std::uint64_t>("section seed");
    s.state = r.blob("section state");
    throw_if_failed(r);
    c.sections.push_back(std::move(s));
  }
  if (r.remaining() != 0) {
    throw CheckpointError("length", std::to_string(r.remaining()) + " bytes left in the body after its last section");
  }
  return c;
}

void check_same_simulation(const Checkpoint& found, const Checkpoint& expected) {
  if (found.scene != expected.scene) {
    throw CheckpointError("scene", "the checkpoint is of scene \"" + found.scene + "\", this node runs \"" +
                                       expected.scene + "\"");
  }
  const auto describe = [](const Checkpoint& c) {
    std::string out;
    for (const auto& s : c.sections) out += (out.empty() ? "" : ", ") + s.path + " " + s.type;
    return out.empty() ? std::string("none") : out;
  };
  bool same_effects = found.sections.size() == expected.sections.size();
  for (std::size_t i = 0; same_effects && i < found.sections.size(); ++i) {
    same_effects = found.sections[i].path == expected.sections[i].path &&
                   found.sections[i].type == expected.sections[i].type;
  }
  if (!same_effects) {
    throw CheckpointError("effects", "the checkpoint holds the state of " + describe(found) + ", the scene's are " +
                                         describe(expected));
  }
  for (std::size_t i = 0; i < found.sections.size(); ++i) {
    const auto& f = found.sections[i];
    const auto& e = expected.sections[i];
    if (f.seed != e.seed) {
      throw CheckpointError(f.path + ".seed", "the checkpoint has seed " + std::to_string(f.seed) + ", the scene has " +
                                                  std::to_string(e.seed));
    }
  }
  if (found.parameters != expected.parameters) {
    throw CheckpointError("parameters", "the checkpoint's objects and effects hash to " + hex(found.parameters) +
                                            ", the scene's to " + hex(expected.parameters) +
                                            " (the scene file changed: another simulation)");
  }
}

std::uint64_t scene_parameters(const Scene& scene) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const auto* parts : {&scene.objects, &scene.effects}) {
    for (const TypedSpec& spec : *parts) {
      hash = fnv1a(spec.type, hash);
      hash = fnv1a(spec.params.dump(), hash);  // nlohmann's objects keep their keys sorted
    }
    hash = fnv1a("|", hash);
  }
  return hash;
}

}  // namespace aquapool::render
