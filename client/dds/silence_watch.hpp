#pragma once
// When a barrier member counts as silent: killed, or too busy to say otherwise.
// Members write a heartbeat every SyncChannels::kHeartbeatEvery and an arrival every
// frame; each sign of life is noted here with the time it was taken. A member is
// silent once it has said nothing for longer than kQuickest and than kSlack times the
// longest gap between its signs over the last one to two seconds. On a quiet host the
// gaps are a heartbeat long and a killed member is let go after kQuickest, two frames
// at 30 fps; on a host busy enough to hold a member up for 40 ms the allowance grows
// to 120 ms, so that member is not let go while alive (that would make it present a
// frame alone). Until a member has been heard for a whole window its gaps say little,
// and it gets kUnlearned. A member never heard from is never silent: the barrier's
// timeout covers it.
//
// No clock and no DDS: times are passed in. Not thread-safe; the owner locks.

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace aquapool::client::dds {

class SilenceWatch {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kQuickest{60};
  static constexpr std::chrono::milliseconds kUnlearned{150};
  static constexpr int kSlack = 3;
  static constexpr std::chrono::milliseconds kWindow{1000};

  void heard(const std::string& member, Clock::time_point at);

  struct Silent {
    std::string member;
    Clock::duration for_how_long;
  };
  // The members silent at `now`, with how long they have been.
  std::vector<Silent> silent(Clock::time_point now) const;
  // How long `member` may be silent before it is (kQuickest for one never heard).
  Clock::duration allowance(const std::string& member) const;

 private:
  struct Member {
    Clock::time_point first{};
    Clock::time_point last{};
    Clock::time_point window_start{};
    Clock::duration longest_gap{};           // in the window now running
    Clock::duration previous_longest_gap{};  // in the window before it
  };
  static Clock::duration allowance(const Member& m);
  std::map<std::string, Member> members_;
};

}  // namespace aquapool::client::dds
