#include "node/frame_tap.hpp"

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

namespace aquapool::node {
namespace {

constexpr std::uint32_t kTapMagic = 0x50415451;  // "QTAP"
constexpr std::uint32_t kTapVersion = 3;  // 3: FrameInfo has the draw end, the grid period and locked D

struct TapHeader {
  std::uint32_t magic;
  std::uint32_t version;
  std::uint32_t width;
  std::uint32_t height;
  std::uint32_t slots;
  std::uint32_t reserved;
  std::atomic<std::uint64_t> published;  // frames presented so far
};

struct SlotHeader {
  std::atomic<std::uint64_t> sequence;  // odd while the writer is inside the slot
  FrameInfo info;
};

std::size_t frame_bytes(std::uint32_t w, std::uint32_t h) { return std::size_t{w} * h * 4; }
std::size_t slot_stride(std::uint32_t w, std::uint32_t h) {
  return (sizeof(SlotHeader) + frame_bytes(w, h) + 63) / 64 * 64;
}
std::size_t total_size(std::uint32_t w, std::uint32_t h, std::uint32_t slots) {
  return 64 + slot_stride(w, h) * slots;
}

TapHeader* header(void* base) { return static_cast<TapHeader*>(base); }
SlotHeader* slot(void* base, std::uint32_t index) {
  const TapHeader* h = header(base);
  return reinterpret_cast<SlotHeader*>(static_cast<char*>(base) + 64 + slot_stride(h->width, h->height) * index);
}
std::uint8_t* slot_pixels(SlotHeader* s) { return reinterpret_cast<std::uint8_t*>(s + 1); }

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what + ": " + std::strerror(errno)); }

std::string shm_path(const std::string& name) { return "/" + name; }

}  // namespace

std::string tap_name(const std::string& run_id, const std::string& display) {
  return "aquapool-" + run_id + "-" + display;
}

FrameTapWriter::FrameTapWriter(const std::string& name, std::uint32_t width, std::uint32_t height,
                               std::uint32_t slots)
    : name_(name), size_(total_size(width, height, slots)) {
  static_assert(sizeof(TapHeader) <= 64);
  if (width == 0 || height == 0 || slots == 0) throw std::invalid_argument("frame tap needs a non-empty frame");
  shm_unlink(shm_path(name_).c_str());
  const int fd = shm_open(shm_path(name_).c_str(), O_CREAT | O_EXCL | O_RDWR, 0600);
  if (fd < 0) fail("shm_open " + name_);
  if (ftruncate(fd, static_cast<off_t>(size_)) != 0) {
    close(fd);
    fail("ftruncate " + name_);
  }
  base_ = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  if (base_ == MAP_FAILED) fail("mmap " + name_);
  TapHeader* h = new (base_) TapHeader{kTapMagic, kTapVersion, width, height, slots, 0, {0}};
  for (std::uint32_t i = 0; i < slots; ++i) new (slot(base_, i)) SlotHeader{{0}, {}};
  h->published.store(0, std::memory_order_release);
}

FrameTapWriter::~FrameTapWriter() {
  munmap(base_, size_);
  shm_unlink(shm_path(name_).c_str());
}

void FrameTapWriter::present(const FrameInfo& info, const std::uint8_t* rgba) {
  TapHeader* h = header(base_);
  const std::uint64_t n = h->published.load(std::memory_order_relaxed);
  SlotHeader* s = slot(base_, static_cast<std::uint32_t>(n % h->slots));
  const std::uint64_t seq = s->sequence.load(std::memory_order_relaxed);
  s->sequence.store(seq + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  s->info = info;
  std::memcpy(slot_pixels(s), rgba, frame_bytes(h->width, h->height));
  s->sequence.store(seq + 2, std::memory_order_release);
  h->published.store(n + 1, std::memory_order_release);
}

FrameTapReader::FrameTapReader(const std::string& name) {
  const int fd = shm_open(shm_path(name).c_str(), O_RDONLY, 0);
  if (fd < 0) fail("frame tap " + name + " is not there");
  TapHeader probe{};
  if (pread(fd, &probe, sizeof(std::uint32_t) * 5, 0) != sizeof(std::uint32_t) * 5 || probe.magic != kTapMagic ||
      probe.version != kTapVersion) {
    close(fd);
    throw std::runtime_error("frame tap " + name + " has no valid header");
  }
  size_ = total_size(probe.width, probe.height, probe.slots);
  base_ = mmap(nullptr, size_, PROT_READ, MAP_SHARED, fd, 0);
  close(fd);
  if (base_ == MAP_FAILED) fail("mmap frame tap " + name);
}

FrameTapReader::~FrameTapReader() { munmap(base_, size_); }

template <typename Accept>
std::optional<TappedFrame> FrameTapReader::read_slot(std::uint32_t index, Accept accept) const {
  const TapHeader* h = header(base_);
  SlotHeader* s = slot(base_, index);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::uint64_t before = s->sequence.load(std::memory_order_acquire);
    if (before == 0) return std::nullopt;  // never written
    if (before % 2 != 0) continue;         // the writer is inside
    TappedFrame frame;
    frame.info = s->info;
    if (!accept(frame.info)) {
      std::atomic_thread_fence(std::memory_order_acquire);
      if (s->sequence.load(std::memory_order_relaxed) == before) return std::nullopt;
      continue;
    }
    frame.width = h->width;
    frame.height = h->height;
    frame.rgba.assign(slot_pixels(s), slot_pixels(s) + frame_bytes(h->width, h->height));
    std::atomic_thread_fence(std::memory_order_acquire);
    if (s->sequence.load(std::memory_order_relaxed) == before) return frame;
  }
  return std::nullopt;
}

std::optional<TappedFrame> FrameTapReader::latest() const {
  const TapHeader* h = header(base_);
  const std::uint64_t n = h->published.load(std::memory_order_acquire);
  if (n == 0) return std::nullopt;
  return read_slot(static_cast<std::uint32_t>((n - 1) % h->slots), [](const FrameInfo&) { return true; });
}

std::optional<TappedFrame> FrameTapReader::shown_at(std::int64_t time_ns) const {
  const TapHeader* h = header(base_);
  // Pick the slot by its header first and copy only its pixels: a grabber reading many
  // nodes at 20 Hz must not fall behind the rings it reads.
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::optional<std::uint32_t> best;
    std::int64_t best_time = 0;
    for (std::uint32_t i = 0; i < h->slots; ++i) {
      SlotHeader* s = slot(base_, i);
      const std::uint64_t before = s->sequence.load(std::memory_order_acquire);
      if (before == 0 || before % 2 != 0) continue;
      const std::int64_t presented = s->info.present_time_ns;
      std::atomic_thread_fence(std::memory_order_acquire);
      if (s->sequence.load(std::memory_order_relaxed) != before) continue;
      if (presented <= time_ns && (!best || presented > best_time)) {
        best = i;
        best_time = presented;
      }
    }
    if (!best) return std::nullopt;
    auto frame = read_slot(*best, [&](const FrameInfo& info) { return info.present_time_ns == best_time; });
    if (frame) return frame;  // else the writer reused that slot meanwhile: look again
  }
  return std::nullopt;
}

std::vector<FrameInfo> FrameTapReader::recent_infos() const {
  const TapHeader* h = header(base_);
  std::vector<FrameInfo> infos;
  for (std::uint32_t i = 0; i < h->slots; ++i) {
    const SlotHeader* s = slot(base_, i);
    const std::uint64_t before = s->sequence.load(std::memory_order_acquire);
    if (before == 0 || before % 2 != 0) continue;
    const FrameInfo info = s->info;
    std::atomic_thread_fence(std::memory_order_acquire);
    if (s->sequence.load(std::memory_order_relaxed) == before) infos.push_back(info);
  }
  std::sort(infos.begin(), infos.end(), [](const FrameInfo& a, const FrameInfo& b) { return a.frame < b.frame; });
  return infos;
}

}  // namespace aquapool::node
