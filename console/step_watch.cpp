#include "console/step_watch.hpp"

#include <algorithm>
#include <map>
#include <optional>

namespace aquapool::console {
namespace {

constexpr std::int64_t kMinuteNs = 60'000'000'000;

// The version shown at `instant_ns`: that of the newest frame presented at or before it.
std::optional<std::uint64_t> shown_at(const std::vector<node::FrameInfo>& recent, std::int64_t instant_ns) {
  std::optional<std::uint64_t> version;
  std::int64_t best = 0;
  for (const auto& f : recent) {
    if (f.present_time_ns <= instant_ns && (!version || f.present_time_ns >= best)) {
      version = f.version;
      best = f.present_time_ns;
    }
  }
  return version;
}

}  // namespace

void StepWatch::check(std::vector<DisplayView>& views, const std::vector<std::vector<node::FrameInfo>>& recent,
                      std::int64_t now_ns) {
  while (!last_minute_.empty() && now_ns - last_minute_.front().at_ns > kMinuteNs) {
    if (last_minute_.front().out_of_step) --count_.out_of_step_last_minute;
    --count_.checks_last_minute;
    last_minute_.pop_front();
  }
  // Until a new instant is checked, the displays keep the marks of the last check.
  const auto keep_marks = [&] {
    for (std::size_t i = 0; i < views.size(); ++i) views[i].out_of_step = i < marks_.size() && marks_[i];
  };

  std::optional<std::int64_t> instant;
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (views[i].stale || recent[i].empty()) continue;
    const auto newest = recent[i].back().present_time_ns;
    instant = instant ? std::min(*instant, newest) : newest;
  }
  if (!instant || *instant <= last_instant_ns_) return keep_marks();

  std::vector<std::optional<std::uint64_t>> shown(views.size());
  std::map<std::uint64_t, std::size_t> votes;
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (views[i].stale || recent[i].empty()) continue;
    shown[i] = shown_at(recent[i], *instant);
    if (shown[i]) ++votes[*shown[i]];
  }
  std::size_t compared = 0;
  for (const auto& [version, n] : votes) compared += n;
  if (compared < 2) return keep_marks();
  last_instant_ns_ = *instant;

  // The map is ordered by version, so on a tie the later (newer) one wins.
  std::uint64_t agreed = 0;
  std::size_t most = 0;
  for (const auto& [version, n] : votes) {
    if (n >= most) {
      agreed = version;
      most = n;
    }
  }
  bool out_of_step = false;
  marks_.assign(views.size(), false);
  for (std::size_t i = 0; i < views.size(); ++i) {
    marks_[i] = shown[i] && *shown[i] != agreed;
    views[i].out_of_step = marks_[i];
    out_of_step = out_of_step || marks_[i];
  }
  last_minute_.push_back({now_ns, out_of_step});
  ++count_.checks_last_minute;
  ++count_.checks_total;
  if (out_of_step) {
    ++count_.out_of_step_last_minute;
    ++count_.out_of_step_total;
  }
}

}  // namespace aquapool::console
