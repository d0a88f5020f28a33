// Barriers and the clock over DDS without a server, between real member processes
// (dds_sync_peer_main.cpp) on loopback: lock-step, a killed member, a restarted one,
// the clock reference and its hand-over, and pings to a reference that never answers.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include <dds/dds.h>

#include "client/client.hpp"
#include "client/dds/dds_transport.hpp"
#include "protocol/steady_clock.hpp"
#include "tests/dds/candidate_writer.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/process.hpp"

namespace aquapool::client {
namespace {

using namespace std::chrono_literals;
using test::eventually;
using test::test_dds_domain;

struct Arrival {
  std::uint64_t frame = 0;
  std::int64_t at_ns = 0;
};

struct Release {
  std::uint64_t asked = 0;
  std::uint64_t frame = 0;
  std::uint64_t version = 0;
  std::uint32_t members = 0;
  std::int64_t elapsed_ms = 0;
  std::int64_t at_ns = 0;
  std::int64_t present_at_ns = 0;  // on the reference's clock, this host's here
};

struct Sample {
  std::string reference;
  ClockSample clock;
};

// A member process whose lines a thread collects while the test waits. It speaks on
// stdout, logs on stderr, and exits when its stdin closes.
class Member {
 public:
  explicit Member(std::vector<std::string> args)
      : process_({.argv = with_domain(std::move(args)), .split_stderr = true, .stdin_pipe = true}) {
    std::istringstream first(process_.next_line());
    std::string word;
    first >> word >> guid_;
    if (word != "member") throw std::runtime_error("the sync peer did not name itself");
    reader_ = std::thread([this] { collect(); });
  }
  ~Member() {
    finish();
    reader_.join();
  }
  Member(const Member&) = delete;
  Member& operator=(const Member&) = delete;

  const std::string& guid() const { return guid_; }
  // The peer's log (its stderr), for a failure message.
  std::string log() const { return test::read_text(process_.errors_path()); }
  void kill_now() { process_.kill(); }
  void finish() {
    process_.close_input();
    process_.wait(5s);
  }

  std::vector<Arrival> arrivals() const {
    std::lock_guard lock(mutex_);
    return arrivals_;
  }
  std::vector<Release> releases() const {
    std::lock_guard lock(mutex_);
    return releases_;
  }
  std::vector<Sample> samples() const {
    std::lock_guard lock(mutex_);
    return samples_;
  }
  bool done() const {
    std::lock_guard lock(mutex_);
    return done_;
  }
  // Whether everything the process wrote has been read: it exited and its output
  // ended. Only then are arrivals() all it made.
  bool drained() const {
    std::lock_guard lock(mutex_);
    return drained_;
  }
  // The newest frame it said it was arriving at (it says so before it arrives).
  std::uint64_t newest_arrival() const {
    std::lock_guard lock(mutex_);
    return arrivals_.empty() ? 0 : arrivals_.back().frame;
  }
  std::uint64_t newest_release() const {
    std::lock_guard lock(mutex_);
    return releases_.empty() ? 0 : releases_.back().frame;
  }

 private:
  static std::vector<std::string> with_domain(std::vector<std::string> args) {
    args.insert(args.begin(), {AQUAPOOL_DDS_SYNC_PEER, "--domain", std::to_string(test_dds_domain())});
    return args;
  }

  void collect() {
    try {
      for (;;) {
        std::istringstream words(process_.next_line({.time = 600s}));
        std::string kind;
        words >> kind;
        std::lock_guard lock(mutex_);
        if (kind == "arrive") {
          Arrival a;
          words >> a.frame >> a.at_ns;
          arrivals_.push_back(a);
        } else if (kind == "release") {
          Release r;
          words >> r.asked >> r.frame >> r.version >> r.members >> r.elapsed_ms >> r.at_ns >> r.present_at_ns;
          releases_.push_back(r);
        } else if (kind == "sample") {
          Sample s;
          words >> s.reference >> s.clock.t1 >> s.clock.t2 >> s.clock.t3 >> s.clock.t4;
          samples_.push_back(s);
        } else if (kind == "done") {
          done_ = true;
        }
      }
    } catch (const std::runtime_error&) {
      // The process exited (or was killed): nothing more to read.
    }
    std::lock_guard lock(mutex_);
    drained_ = true;
  }

  test::Process process_;
  std::string guid_;
  std::thread reader_;
  mutable std::mutex mutex_;
  std::vector<Arrival> arrivals_;
  std::vector<Release> releases_;
  std::vector<Sample> samples_;
  bool done_ = false;
  bool drained_ = false;
};

// Kills `member` and returns the newest frame it arrived at: no release of a later
// frame may count it. Read from its own output once that has ended, not from the
// survivors' output, which a loaded machine lets lag many frames behind.
std::uint64_t kill_and_read_last_arrival(Member& member) {
  member.kill_now();
  EXPECT_TRUE(eventually("the killed member's output to end", [&] { return member.drained(); }, {.time = 10s}));
  return member.newest_arrival();
}

// Every release of a frame after `last_arrival` counted the members without the
// killed one; returns how many there were.
std::size_t expect_releases_after_count(const Member& survivor, std::uint64_t last_arrival, std::uint32_t members) {
  std::size_t after = 0;
  for (const auto& r : survivor.releases()) {
    if (r.frame <= last_arrival) continue;
    ++after;
    EXPECT_EQ(r.members, members) << survivor.guid() << ": release of frame " << r.frame << " (asked " << r.asked
                                  << ") after the killed member's last arrival at " << last_arrival;
  }
  return after;
}

// A clock candidate that never answers a ping offers member "0", below every GUID in
// hex, with valid credentials, so that every transport takes it as the reference.
constexpr const char* kSilentMember = "0";

std::unique_ptr<dds::CandidateWriter> silent_reference(std::uint32_t domain) {
  auto silent = std::make_unique<dds::CandidateWriter>(static_cast<dds_domainid_t>(domain), "", "silent-reference");
  silent->offer(kSilentMember);
  return silent;
}

std::vector<std::string> barrier_args(int index, std::uint64_t frames, int timeout_ms) {
  return {"barrier", "--group", "wall", "--members", "3", "--frames", std::to_string(frames), "--index",
          std::to_string(index), "--timeout-ms", std::to_string(timeout_ms)};
}

// For every frame all of `members` arrived at and every one was released for with all
// of them counted: no one was released before the last of them arrived. (A release
// after a timeout counts fewer, and is meant to come without the absent.) Returns how
// many releases it checked.
std::size_t expect_nobody_released_before_all_arrived(const std::vector<const Member*>& members,
                                                      std::uint64_t from_frame) {
  std::map<std::uint64_t, std::vector<std::int64_t>> arrived;  // frame → each member's arrival
  for (const auto* member : members) {
    for (const auto& a : member->arrivals()) arrived[a.frame].push_back(a.at_ns);
  }
  std::set<std::uint64_t> counted_short;  // frames some member released with fewer counted
  for (const auto* member : members) {
    for (const auto& r : member->releases()) {
      if (r.members < members.size()) counted_short.insert(r.asked);
    }
  }
  std::size_t checked = 0;
  for (const auto* member : members) {
    for (const auto& r : member->releases()) {
      if (r.asked < from_frame || r.asked != r.frame || counted_short.contains(r.asked)) continue;
      const auto& times = arrived[r.asked];
      if (times.size() < members.size()) continue;  // a later member joined past this frame
      ++checked;
      EXPECT_GE(r.at_ns, *std::max_element(times.begin(), times.end()))
          << "member " << member->guid() << " was released for frame " << r.asked << " before all had arrived";
    }
  }
  return checked;
}

TEST(DdsSyncIntegrationTest, ThreeMembersStayInLockStepFor200Frames) {
  constexpr std::uint64_t kFrames = 200;
  // The timeout is a hang guard: no member is late here, so none may time out.
  Member a(barrier_args(0, kFrames, 20000));
  Member b(barrier_args(1, kFrames, 20000));
  Member c(barrier_args(2, kFrames, 20000));
  ASSERT_TRUE(eventually("all three members to finish 200 frames", [&] { return a.done() && b.done() && c.done(); },
                         {.time = 300s}))
      << "reached frames " << a.newest_release() << ", " << b.newest_release() << ", " << c.newest_release();

  for (const auto* member : {&a, &b, &c}) {
    const auto releases = member->releases();
    ASSERT_EQ(releases.size(), kFrames);
    for (std::uint64_t frame = 0; frame < kFrames; ++frame) {
      const auto& r = releases[frame];
      EXPECT_EQ(r.asked, frame);
      EXPECT_EQ(r.frame, frame);
      EXPECT_EQ(r.members, 3u) << "frame " << frame;
      EXPECT_EQ(r.version, 10 * frame) << "the smallest version reported at frame " << frame;
    }
  }
  EXPECT_EQ(expect_nobody_released_before_all_arrived({&a, &b, &c}, 0), 3 * kFrames);

  // One present time a frame for all three, after the last of them arrived (one host:
  // the reference's clock is this one's).
  std::map<std::uint64_t, std::int64_t> last_arrival;
  for (const auto* member : {&a, &b, &c}) {
    for (const auto& arrival : member->arrivals()) {
      last_arrival[arrival.frame] = std::max(last_arrival[arrival.frame], arrival.at_ns);
    }
  }
  for (std::uint64_t frame = 0; frame < kFrames; ++frame) {
    const auto present_at = a.releases()[frame].present_at_ns;
    EXPECT_EQ(b.releases()[frame].present_at_ns, present_at) << "frame " << frame;
    EXPECT_EQ(c.releases()[frame].present_at_ns, present_at) << "frame " << frame;
    EXPECT_GT(present_at, last_arrival[frame]) << "frame " << frame << " presents before its last arrival";
  }
}

TEST(DdsSyncIntegrationTest, AKilledMemberCostsOneTimeoutAndARestartedOneIsReadmitted) {
  constexpr int kTimeoutMs = 1000;
  Member a(barrier_args(0, 0, kTimeoutMs));
  Member b(barrier_args(1, 0, kTimeoutMs));
  auto c = std::make_unique<Member>(barrier_args(2, 0, kTimeoutMs));
  ASSERT_TRUE(eventually("two members released for frame 30",
                         [&] { return a.newest_release() >= 30 && b.newest_release() >= 30; }, {.time = 120s}));

  const auto last_arrival = kill_and_read_last_arrival(*c);
  ASSERT_TRUE(eventually("the others 30 frames past the killed member's last arrival",
                         [&] { return std::min(a.newest_release(), b.newest_release()) >= last_arrival + 30; },
                         {.time = 120s}))
      << "the others stopped at " << a.newest_release() << " and " << b.newest_release() << "\n--- a's log:\n"
      << a.log() << "\n--- b's log:\n" << b.log();
  for (const auto* member : {&a, &b}) {
    EXPECT_GE(expect_releases_after_count(*member, last_arrival, 2), 30u);
    // A wait of most of a timeout: the frame the kill interrupted, at most once.
    const auto releases = member->releases();
    EXPECT_LE(std::count_if(releases.begin(), releases.end(),
                            [](const Release& r) { return r.elapsed_ms >= kTimeoutMs * 9 / 10; }),
              1)
        << member->guid() << " waited out the timeout more than once";
  }

  const auto restarted_at = protocol::steady_now_ns();
  const auto frame_at_restart = std::max(a.newest_release(), b.newest_release());
  c.reset();  // reaps the killed process
  Member restarted(barrier_args(2, 0, kTimeoutMs));
  const auto counted_by_all = [&] {
    const auto three_after_restart = [&](const Member& m) {
      const auto releases = m.releases();
      return std::count_if(releases.begin(), releases.end(),
                           [&](const Release& r) { return r.at_ns > restarted_at && r.members == 3; }) >= 20;
    };
    return three_after_restart(a) && three_after_restart(b) && three_after_restart(restarted);
  };
  ASSERT_TRUE(eventually("20 releases counting all three after the restart", counted_by_all, {.time = 120s}))
      << "the restarted member was not re-admitted";
  const auto first = restarted.releases().front();
  EXPECT_GE(first.frame + 1, frame_at_restart) << "the restarted member did not take up the group's numbering";
  // Lock-step again, from the first frame all three arrived at.
  const auto releases = restarted.releases();
  const auto rejoined = std::find_if(releases.begin(), releases.end(), [](const Release& r) {
                          return r.members == 3 && r.asked == r.frame;
                        })->asked;
  EXPECT_GT(expect_nobody_released_before_all_arrived({&a, &b, &restarted}, rejoined), 0u);
}

TEST(DdsSyncIntegrationTest, AKilledMemberFallsSilentAndIsNotWaitedForLongBeforeTheTimeout) {
  // A timeout far longer than this test waits, and a wait shorter than Cyclone's
  // participant lease (10 s): only the heartbeat's silence can let the others past
  // the frame the kill interrupted.
  constexpr int kTimeoutMs = 60'000;
  Member a(barrier_args(0, 0, kTimeoutMs));
  Member b(barrier_args(1, 0, kTimeoutMs));
  Member c(barrier_args(2, 0, kTimeoutMs));
  ASSERT_TRUE(eventually("two members released for frame 20",
                         [&] { return a.newest_release() >= 20 && b.newest_release() >= 20; }, {.time = 120s}));
  const auto last_arrival = kill_and_read_last_arrival(c);
  // Well short of the lease and the timeout: only the heartbeat's silence can do it.
  ASSERT_TRUE(eventually("the others 20 frames past the killed member's last arrival",
                         [&] { return std::min(a.newest_release(), b.newest_release()) >= last_arrival + 20; },
                         {.time = 5s}))
      << "the others stopped at " << a.newest_release() << " and " << b.newest_release() << "\n--- a's log:\n"
      << a.log() << "\n--- b's log:\n" << b.log();
  for (const auto* member : {&a, &b}) EXPECT_GE(expect_releases_after_count(*member, last_arrival, 2), 20u);
}

TEST(DdsSyncIntegrationTest, TheLowestGuidIsTheClockAndItsLeavingHandsOver) {
  std::vector<std::unique_ptr<Member>> members;
  for (int i = 0; i < 3; ++i) members.push_back(std::make_unique<Member>(std::vector<std::string>{"clock", "--interval-ms", "20"}));
  std::sort(members.begin(), members.end(), [](const auto& x, const auto& y) { return x->guid() < y->guid(); });
  Member& lowest = *members[0];
  Member& middle = *members[1];
  Member& highest = *members[2];

  const auto measured_against = [](const Member& m, const std::string& reference, std::size_t n) {
    const auto samples = m.samples();
    return static_cast<std::size_t>(std::count_if(samples.begin(), samples.end(), [&](const Sample& s) {
             return s.reference == reference;
           })) >= n;
  };
  ASSERT_TRUE(eventually("10 samples against the lowest GUID from each of the others", [&] {
    return measured_against(highest, lowest.guid(), 10) && measured_against(middle, lowest.guid(), 10);
  }, {.time = 60s}))
      << "the members did not agree on the lowest GUID as the reference";
  // One host, one steady clock: a reply is stamped after its request was sent and
  // before its answer arrived, so the offset lies within half the round trip, around 0.
  const auto expect_one_time_base = [](const Member& m, const std::string& reference) {
    for (const auto& s : m.samples()) {
      if (s.reference != reference || s.clock.t1 == s.clock.t4) continue;
      EXPECT_LE(s.clock.t1, s.clock.t2);
      EXPECT_LE(s.clock.t2, s.clock.t3);
      EXPECT_LE(s.clock.t3, s.clock.t4);
      EXPECT_LE(std::abs(s.clock.offset_ns()), s.clock.rtt_ns() / 2 + 1);
    }
  };
  expect_one_time_base(highest, lowest.guid());
  expect_one_time_base(middle, lowest.guid());
  for (const auto& s : lowest.samples()) {
    if (s.reference == lowest.guid()) {
      EXPECT_EQ(s.clock.offset_ns(), 0) << "the reference measures against itself";
    }
  }

  lowest.finish();
  ASSERT_TRUE(eventually("10 samples against the next lowest GUID", [&] {
    return measured_against(highest, middle.guid(), 10) && measured_against(middle, middle.guid(), 10);
  }, {.time = 60s}))
      << "the reference did not pass to the next lowest GUID";
  expect_one_time_base(highest, middle.guid());
}

TEST(DdsSyncIntegrationTest, ABadBarrierIsRefusedAsOnTcpAndASingleMemberIsReleasedAtOnce) {
  TransportOptions options;
  options.dds_domain = test_dds_domain();
  DdsTransport transport(options);
  transport.connect();
  const struct {
    protocol::BarrierArrive arrive;
    const char* names;
  } cases[] = {{{"", 0, 0, 2}, "group is empty"}, {{"wall", 0, 0, 0}, "expects 0 members"}};
  for (const auto& c : cases) {
    try {
      transport.barrier(c.arrive, 100ms);
      FAIL() << c.names;
    } catch (const protocol::ProtocolError& error) {
      EXPECT_EQ(error.code(), protocol::ErrorCode::InvalidArgument);
      EXPECT_NE(std::string(error.what()).find(c.names), std::string::npos) << error.what();
    }
  }
  const auto alone = "alone." + std::to_string(getpid());
  const auto release = transport.barrier({alone, 4, 17, 1}, 5000ms);
  ASSERT_TRUE(release);
  EXPECT_EQ(release->frame, 4u);
  EXPECT_EQ(release->version, 17u);
  EXPECT_EQ(release->members, 1u);
}

TEST(DdsSyncIntegrationTest, APingToAReferenceThatLeavesEndsWhenItLeavesNotAtItsTimeout) {
  TransportOptions options;
  options.dds_domain = test_dds_domain();
  // Had the ping waited for its timeout, it would fail with "no answer" instead.
  options.request_timeout = 60s;
  DdsTransport transport(options);
  transport.connect();
  const auto silent = silent_reference(options.dds_domain);
  ASSERT_TRUE(eventually("the silent candidate becomes the reference",
                         [&] { return transport.clock_reference() == kSilentMember; }));

  std::string error;
  std::thread pinging([&] {
    try {
      transport.clock_ping();
    } catch (const protocol::ProtocolError& e) {
      error = e.what();
    }
  });
  const bool waiting = eventually("the ping reaches the silent reference",
                                  [&] { return silent->pings_to(kSilentMember) > 0; });
  EXPECT_TRUE(waiting);
  silent->withdraw();
  pinging.join();
  EXPECT_NE(error.find("left before it answered"), std::string::npos) << error;
  EXPECT_NE(transport.clock_reference(), kSilentMember);
}

// The clock thread of a Client pings on its own; destroying the Client must not wait
// out a ping's request timeout (aquapool-bench compare's peers were killed for it).
TEST(DdsSyncIntegrationTest, AClientClosesAtOnceWhileItsClockPingWaitsForAnAnswer) {
  auto options = test::dds_client_options("node");
  // A timeout no test run outlasts: ~Client can return within the hang guard only by
  // not waiting for its ping.
  options.request_timeout = std::chrono::hours(1);
  options.clock_interval = 20ms;
  auto client = std::make_unique<Client>(options);
  DdsTransport observer(options);  // sees the reference the client's transport sees
  observer.connect();
  const auto silent = silent_reference(options.dds_domain);
  ASSERT_TRUE(eventually("the silent candidate becomes the reference",
                         [&] { return observer.clock_reference() == kSilentMember; }));
  ASSERT_TRUE(eventually("the client's clock ping reaches the silent reference",
                         [&] { return silent->pings_to(kSilentMember) > 0; }));

  std::atomic<bool> closed{false};
  std::thread closing([&] {
    client.reset();
    closed = true;
  });
  EXPECT_TRUE(eventually("~Client to return while its ping waits", [&] { return closed.load(); }))
      << "~Client waited for its clock ping's timeout";
  if (!closed) silent->withdraw();  // ends the ping, so that the thread can be joined
  closing.join();
}

}  // namespace
}  // namespace aquapool::client
