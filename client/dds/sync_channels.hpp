#pragma once
// Swap barriers and the shared clock over DDS, without a server (docs/DDS.md,
// "Barrier and clock without a server"). Owned by a DdsTransport's participant.
//
// Barrier: every member writes its arrivals to a topic keyed by (group, member) and
// reads everyone's; each member decides its release itself (client/dds/barrier_view.hpp).
// Clock: every participant offers itself as a reference; the one with the lowest
// GUID alive is the reference, answers clock requests, and its steady clock is the
// time base; it pings nobody (offset 0). When the reference changes, `on_reference`
// runs (on the event thread), so the caller can drop samples of the old time base.
//
// Thread-safety: poll() runs on the transport's event thread; barrier() and
// clock_ping() block their caller (never the event thread) up to their timeout.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "client/clock_sync.hpp"
#include "client/dds/barrier_view.hpp"
#include "client/dds/dds_entity.hpp"
#include "client/dds/dds_qos.hpp"
#include "client/dds/dds_waitset.hpp"
#include "client/dds/ranked_mutex.hpp"
#include "client/dds/silence_watch.hpp"
#include "client/dds/writer_rights.hpp"
#include "protocol/messages.hpp"

namespace aquapool::client::dds {

class SyncChannels {
 public:
  // How often poll() must run: each run says this member is alive when due.
  // A member silent for longer than its allowance (silence_watch.hpp) is not waited
  // for at a barrier: lapsed, re-admitted when it arrives again.
  static constexpr std::chrono::milliseconds kHeartbeatEvery{10};
  // How long after a barrier's last arrival its frame is presented: aquapoold's
  // default lead, which covers the arrival reaching every member on a LAN and their
  // threads waking, as it covers a server's release reaching its members.
  static constexpr std::chrono::milliseconds kPresentLead{5};

  // Topics, readers and writers are made in `participant`, the writers with
  // `credentials` as USER_DATA, and the readers watched by `waitset`. They keep the
  // participant alive until this is destroyed (client/dds/dds_entity.hpp).
  SyncChannels(const Entity& participant, Waitset& waitset, std::string_view credentials, std::string self,
               std::chrono::milliseconds request_timeout, WriterRights& rights,
               std::function<void(const std::string& reference)> on_reference);
  SyncChannels(const SyncChannels&) = delete;
  SyncChannels& operator=(const SyncChannels&) = delete;

  // Takes what the readers hold: arrivals, candidates, clock requests (answered if
  // this participant is the reference) and replies.
  void poll();
  // Wakes every waiter; later calls throw ShuttingDown.
  void close();

  std::optional<protocol::BarrierRelease> barrier(const protocol::BarrierArrive& arrive,
                                                  std::chrono::milliseconds timeout);
  ClockSample clock_ping();
  std::string reference() const;

 private:
  void beat();
  void take_heartbeats();
  // The group's view, made on first use. Call with mutex_ held.
  BarrierView& group_view(const std::string& group);
  // Lapses the members of `view` that fell silent before arriving at `frame`.
  void lapse_silent(BarrierView& view, const std::string& group, std::uint64_t frame);
  void take_arrivals();
  void take_candidates();
  void answer_requests();
  void take_replies();

  std::string self_;
  std::chrono::milliseconds request_timeout_;
  WriterRights& rights_;
  std::function<void(const std::string&)> on_reference_;
  // One topic's reader and writer; they keep the topic alive.
  struct Channel {
    Entity reader;
    Entity writer;
  };
  static Channel open_channel(const Entity& participant, Waitset& waitset, const dds_topic_descriptor_t& type,
                              const char* name, Qos qos, std::string_view credentials, std::int32_t reader_depth);

  Channel arrival_;
  Channel heartbeat_;
  Channel candidate_;
  Channel request_;
  Channel reply_;

  mutable RankedMutex mutex_{LockRank::SyncState};
  std::condition_variable_any changed_;
  bool closed_ = false;
  std::map<std::string, BarrierView> groups_;
  std::map<std::string, BarrierDecision> last_release_;  // per group, for the next arrival
  SilenceWatch heard_;  // each member's heartbeats and arrivals
  std::chrono::steady_clock::time_point last_beat_{};
  std::set<std::string> candidates_;  // participants alive that offer a clock, this one included
  std::string announced_reference_;
  // The offset to the reference's clock, from the pings this transport's caller makes
  // (the same samples its own ClockSync gets): arrivals are stamped on that time base.
  ClockSync reference_clock_;
  std::uint64_t next_sequence_ = 0;
  std::map<std::uint64_t, ClockSample> replies_;  // by sequence, until clock_ping takes them
};

}  // namespace aquapool::client::dds
