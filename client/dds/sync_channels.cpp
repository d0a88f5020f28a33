#include "client/dds/sync_channels.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <iterator>
#include <vector>

#include "client/dds/dds_call.hpp"
#include "client/dds/dds_qos.hpp"
#include "client/dds/take_samples.hpp"
#include "protocol/clock_domain.hpp"
#include "protocol/steady_clock.hpp"
#include "sync_topics.h"

namespace aquapool::client::dds {

using protocol::ErrorCode;
using protocol::ProtocolError;

namespace {

// Enough history per member for the frames a decision looks at (a member is at
// most one frame ahead of another), with room for a burst between two takes.
constexpr int32_t kArrivalDepth = 4;
constexpr int32_t kArrivalReaderDepth = 16;
// One outstanding ping per requester: only the newest request and reply matter.
constexpr int32_t kClockDepth = 1;

Qos sync_qos(std::chrono::milliseconds timeout, dds_durability_kind_t durability, int32_t depth) {
  Qos qos;
  qos.reliable(timeout).durability(durability).keep_last(depth);
  return qos;
}

}  // namespace

// A reader and a writer of one topic, the writer with this participant's credentials.
SyncChannels::Channel SyncChannels::open_channel(const Entity& participant, Waitset& waitset,
                                                 const dds_topic_descriptor_t& type, const char* name, Qos qos,
                                                 std::string_view credentials, int32_t reader_depth) {
  const auto topic = create_topic(participant, type, name, qos.get());
  Qos writer_qos(qos);
  writer_qos.user_data(credentials);
  auto writer = create_writer(topic, writer_qos.get());
  Channel channel{create_reader(topic, qos.keep_last(reader_depth).get()), std::move(writer)};
  waitset.watch(channel.reader);
  return channel;
}

SyncChannels::SyncChannels(const Entity& participant, Waitset& waitset, std::string_view credentials, std::string self,
                           std::chrono::milliseconds request_timeout, WriterRights& rights,
                           std::function<void(const std::string&)> on_reference)
    : self_(std::move(self)),
      request_timeout_(request_timeout),
      rights_(rights),
      on_reference_(std::move(on_reference)),
      arrival_(open_channel(participant, waitset, aquapool_dds_BarrierArrival_desc, "aquapool_barrier_arrival",
                            sync_qos(request_timeout, DDS_DURABILITY_TRANSIENT_LOCAL, kArrivalDepth), credentials,
                            kArrivalReaderDepth)),
      heartbeat_(open_channel(participant, waitset, aquapool_dds_Heartbeat_desc, "aquapool_heartbeat",
                              sync_qos(request_timeout, DDS_DURABILITY_VOLATILE, 1), credentials, 1)),
      candidate_(open_channel(participant, waitset, aquapool_dds_ClockCandidate_desc, "aquapool_clock_candidate",
                              sync_qos(request_timeout, DDS_DURABILITY_TRANSIENT_LOCAL, 1), credentials, 1)),
      // TRANSIENT_LOCAL although a ping is short-lived: a reference found through its
      // candidate sample may not have matched this writer yet (nor its reply writer this
      // reader); the newest request and reply then still arrive once they match, instead
      // of the ping waiting out the whole timeout.
      request_(open_channel(participant, waitset, aquapool_dds_ClockRequest_desc, "aquapool_clock_request",
                            sync_qos(request_timeout, DDS_DURABILITY_TRANSIENT_LOCAL, kClockDepth), credentials,
                            kClockDepth)),
      reply_(open_channel(participant, waitset, aquapool_dds_ClockReply_desc, "aquapool_clock_reply",
                          sync_qos(request_timeout, DDS_DURABILITY_TRANSIENT_LOCAL, kClockDepth), credentials,
                          kClockDepth)) {
  candidates_.insert(self_);
  announced_reference_ = self_;
  aquapool_dds_ClockCandidate candidate{};
  candidate.member = self_.data();
  write(candidate_.writer, &candidate, "offering this participant as a clock reference");
}

void SyncChannels::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

void SyncChannels::poll() {
  beat();
  take_heartbeats();
  take_arrivals();
  take_candidates();
  answer_requests();
  take_replies();
  changed_.notify_all();
}

void SyncChannels::beat() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_beat_ < kHeartbeatEvery) return;
  last_beat_ = now;
  aquapool_dds_Heartbeat sample{};
  sample.member = self_.data();
  write(heartbeat_.writer, &sample, "writing a heartbeat");
}

void SyncChannels::take_heartbeats() {
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  take_samples<aquapool_dds_Heartbeat>(heartbeat_.reader, [&](const aquapool_dds_Heartbeat& sample,
                                                               const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    heard_.heard(sample.member, now);
  });
}

BarrierView& SyncChannels::group_view(const std::string& group) {
  const auto lead = std::chrono::duration_cast<std::chrono::nanoseconds>(kPresentLead).count();
  return groups_.try_emplace(group, self_, lead).first->second;
}

void SyncChannels::lapse_silent(BarrierView& view, const std::string& group, std::uint64_t frame) {
  for (const auto& [member, how_long] : heard_.silent(std::chrono::steady_clock::now())) {
    if (!view.lapse_if_behind(member, frame)) continue;
    using std::chrono::duration_cast, std::chrono::milliseconds;
    spdlog::warn("DDS: barrier '{}' frame {}: member {} silent for {} ms (allowed {} ms), no longer waited for until it "
                 "arrives again",
                 group, frame, member, duration_cast<milliseconds>(how_long).count(),
                 duration_cast<milliseconds>(heard_.allowance(member)).count());
  }
}

void SyncChannels::take_arrivals() {
  std::lock_guard lock(mutex_);
  take_samples<aquapool_dds_BarrierArrival>(arrival_.reader, [&](const aquapool_dds_BarrierArrival& sample,
                                                                 const dds_sample_info_t& info) {
    auto& view = group_view(sample.group);
    if (!info.valid_data) {
      if (info.instance_state != DDS_IST_ALIVE) view.gone(sample.member);
      return;
    }
    if (!rights_.authenticated(info.publication_handle, std::string("barrier ") + sample.group)) {
      return;
    }
    // An arrival is a sign of life as good as a heartbeat. It matters: in about one
    // run in ten of DdsSyncIntegrationTest's kill case, the last member to join had
    // its heartbeats reach no one while its arrivals reached everyone (cause not yet
    // found), and a member never heard from can never fall silent.
    heard_.heard(sample.member, std::chrono::steady_clock::now());
    BarrierArrivalSample arrival{sample.member, sample.frame,           sample.version,
                                 sample.expected, sample.arrived_at_ns, {},
                                 std::nullopt};
    if (sample.released) {
      arrival.released = BarrierDecision{sample.released_frame, sample.released_version, sample.released_members, false,
                                         sample.released_present_at_ns};
    }
    for (std::uint32_t i = 0; i < sample.lapsed._length; ++i) {
      arrival.lapsed.push_back({sample.lapsed._buffer[i].member, sample.lapsed._buffer[i].frame});
    }
    view.arrival(arrival);
  });
}

void SyncChannels::take_candidates() {
  std::unique_lock lock(mutex_);
  take_samples<aquapool_dds_ClockCandidate>(candidate_.reader, [&](const aquapool_dds_ClockCandidate& sample,
                                                                   const dds_sample_info_t& info) {
    if (sample.member == self_) return;
    if (!info.valid_data) {
      if (info.instance_state != DDS_IST_ALIVE) candidates_.erase(sample.member);
      return;
    }
    // A forged candidate with a low GUID would otherwise become everyone's time base.
    if (rights_.authenticated(info.publication_handle, "clock reference")) {
      candidates_.insert(sample.member);
    }
  });
  const auto now = *candidates_.begin();
  if (now == announced_reference_) return;
  announced_reference_ = now;
  reference_clock_.reset();  // its samples measured the old time base
  lock.unlock();  // the callback reaches the caller's own locks
  spdlog::debug("DDS: clock reference is now participant {}{}", now, now == self_ ? " (this one)" : "");
  if (on_reference_) on_reference_(now);
}

void SyncChannels::answer_requests() {
  std::vector<aquapool_dds_ClockReply> replies;
  std::vector<std::string> requesters;
  take_samples<aquapool_dds_ClockRequest>(request_.reader, [&](const aquapool_dds_ClockRequest& sample,
                                                               const dds_sample_info_t& info) {
    if (!info.valid_data || sample.reference != self_) return;
    const auto received = protocol::steady_now_ns();
    if (!rights_.authenticated(info.publication_handle, "clock request")) return;
    requesters.emplace_back(sample.requester);
    aquapool_dds_ClockReply reply{};
    reply.ping = sample.ping;
    reply.t1 = sample.t1;
    reply.t2 = received;
    const auto& domain = protocol::this_clock_domain();
    std::copy(domain.begin(), domain.end(), reply.clock_domain);
    replies.push_back(reply);
  });
  for (std::size_t i = 0; i < replies.size(); ++i) {
    replies[i].requester = requesters[i].data();
    replies[i].reference = self_.data();
    replies[i].t3 = protocol::steady_now_ns();
    try {
      write(reply_.writer, &replies[i], "answering a clock request of " + requesters[i]);
    } catch (const DdsError& error) {
      // The requester's ping then times out; the event thread must go on.
      spdlog::warn("DDS: {}", error.what());
    }
  }
}

void SyncChannels::take_replies() {
  std::lock_guard lock(mutex_);
  take_samples<aquapool_dds_ClockReply>(reply_.reader, [&](const aquapool_dds_ClockReply& sample,
                                                           const dds_sample_info_t& info) {
    if (!info.valid_data || sample.requester != self_) return;
    const auto t4 = protocol::steady_now_ns();
    if (!rights_.authenticated(info.publication_handle, "clock reply")) return;
    protocol::ClockDomain domain{};
    std::copy(std::begin(sample.clock_domain), std::end(sample.clock_domain), domain.begin());
    replies_[sample.ping] = {sample.t1, sample.t2, sample.t3, t4, protocol::same_clock(domain, protocol::this_clock_domain())};
  });
}

std::string SyncChannels::reference() const {
  std::lock_guard lock(mutex_);
  return *candidates_.begin();
}

ClockSample SyncChannels::clock_ping() {
  std::unique_lock lock(mutex_);
  if (closed_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is closed");
  const auto reference = *candidates_.begin();
  if (reference == self_) {
    // This participant's clock is the time base.
    const auto now = protocol::steady_now_ns();
    const ClockSample own{now, now, now, now, true};
    reference_clock_.add(own);
    return own;
  }
  const auto sequence = ++next_sequence_;
  lock.unlock();
  aquapool_dds_ClockRequest request{};
  request.requester = self_.data();
  request.reference = const_cast<char*>(reference.c_str());
  request.ping = sequence;
  request.t1 = protocol::steady_now_ns();
  write(request_.writer, &request, "sending a clock request");
  lock.lock();
  // A reference that leaves cleanly disposes of its candidate at once; its answer will
  // not come, so the ping ends then rather than at the timeout.
  const auto reference_left = [&] { return !candidates_.contains(reference); };
  const bool answered = changed_.wait_for(
      lock, request_timeout_, [&] { return closed_ || replies_.contains(sequence) || reference_left(); });
  if (closed_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport closed during a clock ping");
  if (!replies_.contains(sequence) && reference_left()) {
    throw ProtocolError(ErrorCode::Timeout, "the clock reference participant " + reference + " left before it answered");
  }
  if (!answered) {
    throw ProtocolError(ErrorCode::Timeout, "no clock reply from the reference participant " + reference + " within " +
                                                std::to_string(request_timeout_.count()) + " ms");
  }
  const auto sample = replies_.at(sequence);
  // Replies to pings that timed out are never taken: drop them with this one.
  replies_.erase(replies_.begin(), std::next(replies_.find(sequence)));
  reference_clock_.add(sample);
  return sample;
}

std::optional<protocol::BarrierRelease> SyncChannels::barrier(const protocol::BarrierArrive& arrive,
                                                              std::chrono::milliseconds timeout) {
  if (arrive.group.empty()) throw ProtocolError(ErrorCode::InvalidArgument, "barrier group is empty");
  if (arrive.expected == 0) {
    throw ProtocolError(ErrorCode::InvalidArgument,
                        "barrier '" + arrive.group + "' expects 0 members; it needs at least 1");
  }
  std::unique_lock lock(mutex_);
  if (closed_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is closed");
  auto& view = group_view(arrive.group);
  const auto previous = last_release_.find(arrive.group);
  const std::int64_t arrived_at = protocol::steady_now_ns() + reference_clock_.estimate().offset_ns;
  BarrierArrivalSample mine{self_,
                            arrive.frame,
                            arrive.version,
                            arrive.expected,
                            arrived_at,
                            view.lapsed(),
                            previous == last_release_.end() ? std::nullopt : std::optional(previous->second)};
  view.arrival(mine);
  lock.unlock();

  std::vector<aquapool_dds_BarrierLapseEntry> lapsed;
  for (auto& entry : mine.lapsed) lapsed.push_back({entry.member.data(), entry.frame});
  aquapool_dds_BarrierArrival sample{};
  sample.group = const_cast<char*>(arrive.group.c_str());
  sample.member = self_.data();
  sample.frame = arrive.frame;
  sample.version = arrive.version;
  sample.expected = arrive.expected;
  sample.arrived_at_ns = arrived_at;
  sample.lapsed._buffer = lapsed.data();
  sample.lapsed._length = static_cast<uint32_t>(lapsed.size());
  sample.lapsed._maximum = sample.lapsed._length;
  sample.lapsed._release = false;
  if (mine.released) {
    sample.released = true;
    sample.released_frame = mine.released->frame;
    sample.released_version = mine.released->version;
    sample.released_members = mine.released->members;
    sample.released_present_at_ns = mine.released->present_at_ns;
  }
  write(arrival_.writer, &sample, "writing a barrier arrival");

  const auto deadline = std::chrono::steady_clock::now() + timeout;
  lock.lock();
  std::optional<BarrierDecision> decision;
  changed_.wait_until(lock, deadline, [&] {
    if (closed_) return true;
    lapse_silent(view, arrive.group, arrive.frame);
    return (decision = view.decide(arrive.frame)).has_value();
  });
  if (closed_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport closed during barrier '" + arrive.group + "'");
  if (!decision) {
    decision = view.expire(arrive.frame);
    spdlog::warn("DDS: barrier '{}' frame {}: {} of {} members arrived within {} ms; released without the others, "
                 "who are no longer waited for until they arrive again",
                 arrive.group, arrive.frame, decision->members, arrive.expected, timeout.count());
  }
  last_release_[arrive.group] = *decision;
  // present_at_ns is on the reference's time base, as a server's release is on the
  // server's: the caller's clock sync (over this transport) converts it.
  return protocol::BarrierRelease{arrive.group, decision->frame, decision->version, decision->present_at_ns,
                                  decision->members};
}

}  // namespace aquapool::client::dds
