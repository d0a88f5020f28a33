#include "console/tap_display_source.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <optional>

namespace aquapool::console {
namespace {

std::string this_host() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0) return "localhost";
  return name.data();
}

// The tap's file as it is now: a node that stops removes it, and a node that starts
// (or resizes) creates a new one under the same name, so the inode tells the reader
// whether what it mapped is still what the node writes.
std::optional<std::uint64_t> tap_inode(const std::string& tap) {
  struct stat s {};
  if (::stat(("/dev/shm/" + tap).c_str(), &s) != 0) return std::nullopt;
  return static_cast<std::uint64_t>(s.st_ino);
}

}  // namespace

TapDisplaySource::TapDisplaySource(std::string run_id, StatusOf status_of)
    : run_id_(std::move(run_id)), status_of_(std::move(status_of)), host_(this_host()) {}

DisplayReading TapDisplaySource::read(const std::string& display) {
  DisplayReading reading{.host = host_};
  if (status_of_) reading.status = status_of_(display);
  const std::string tap = node::tap_name(run_id_, display);
  const auto inode = tap_inode(tap);
  auto& open = readers_[display];
  if (!inode) {
    reading.problem = open ? "frame tap " + tap + " vanished (its node stopped)" : "frame tap " + tap + " not found";
    open.reset();
    return reading;
  }
  if (!open || open->inode != *inode) {
    try {
      open.reset(new OpenTap{node::FrameTapReader(tap), *inode});  // the reader cannot move
    } catch (const std::exception& e) {
      open.reset();
      reading.problem = e.what();
      return reading;
    }
  }
  reading.frame = open->reader.latest();
  reading.recent = open->reader.recent_infos();
  if (!reading.frame) reading.problem = "frame tap " + tap + " holds no frame yet";
  return reading;
}

}  // namespace aquapool::console
