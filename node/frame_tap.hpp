#pragma once
// The frame tap: a render node presents every finished frame to a POSIX shared-memory
// ring that the coherence bench reads, like the paper's frame grabber but without
// stealing the nodes' CPU for screen capture.
//
// One writer (the node) and any number of readers (bench processes). Each slot is a
// seqlock: the writer makes its sequence odd, writes, makes it even; a reader that
// sees the sequence change under it retries. Readers never block the writer.

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aquapool::node {

struct FrameInfo {
  std::uint64_t frame = 0;            // the node's frame number, from 0
  std::int64_t present_time_ns = 0;   // CLOCK_MONOTONIC when the frame was presented
  std::uint64_t version = 0;          // data-pool version drawn
  std::uint64_t tick = 0;             // simulation tick drawn
  std::int64_t commit_time_ns = 0;    // server-clock commit stamp of the version drawn
  std::int64_t sensor_time_ns = 0;    // server-clock stamp of the newest head sample drawn; 0: untracked
  std::uint64_t sensor_version = 0;   // sensor-pool version drawn
  std::array<float, 3> eye{};         // the first channel's eye (its midpoint when head-tracked)
  std::int64_t drawn_at_ns = 0;       // CLOCK_MONOTONIC when its drawing ended
  std::int64_t grid_period_ns = 0;    // the pace or grid it was scheduled on (0: none)
  std::int64_t budget_ns = 0;         // locked: the D it drew with (0: other modes)
};

struct TappedFrame {
  FrameInfo info;
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first, as render::Image
};

class FrameTapWriter {
 public:
  // Creates (or replaces) /dev/shm/<name>. Throws std::runtime_error naming the call.
  FrameTapWriter(const std::string& name, std::uint32_t width, std::uint32_t height, std::uint32_t slots = 4);
  ~FrameTapWriter();
  FrameTapWriter(const FrameTapWriter&) = delete;
  FrameTapWriter& operator=(const FrameTapWriter&) = delete;

  void present(const FrameInfo& info, const std::uint8_t* rgba);

 private:
  std::string name_;
  void* base_ = nullptr;
  std::size_t size_ = 0;
};

class FrameTapReader {
 public:
  // Opens an existing tap; throws std::runtime_error if it does not exist (yet).
  explicit FrameTapReader(const std::string& name);
  ~FrameTapReader();
  FrameTapReader(const FrameTapReader&) = delete;
  FrameTapReader& operator=(const FrameTapReader&) = delete;

  // The newest complete frame, or nullopt if none has been presented yet.
  std::optional<TappedFrame> latest() const;
  // What a display showed at `time_ns` (CLOCK_MONOTONIC): the newest frame presented
  // at or before it, if the ring still holds it. A grabber reads a little after
  // `time_ns` so that every node had its chance to present up to it, like a camera
  // capturing genlocked displays at one instant.
  std::optional<TappedFrame> shown_at(std::int64_t time_ns) const;
  // The frame records of every complete slot, without pixels, oldest first: what a
  // reader polling faster than the ring turns over needs to see every frame.
  std::vector<FrameInfo> recent_infos() const;

 private:
  // Copies slot `index` if it is complete and passes `accept`; nullopt otherwise.
  template <typename Accept>
  std::optional<TappedFrame> read_slot(std::uint32_t index, Accept accept) const;

  void* base_ = nullptr;
  std::size_t size_ = 0;
};

// Tap names are "aquapool-<run id>-<display>"; a helper keeps them consistent.
std::string tap_name(const std::string& run_id, const std::string& display);

}  // namespace aquapool::node
