// aquapool-compare-peer: one subscriber or display process of `aquapool-bench
// compare`. It connects to the compared system the bench started, writes --ready once
// it has taken its first message, and ends when the End phase arrives or
// --max-seconds pass, writing what it saw to --result (bench/compare/results.hpp).
//   subscriber: every measured message's receive − send time.
//   display:    a 60 Hz frame loop that "shows" the newest state (free, at its own
//               phase) or, on the CLOCK_MONOTONIC grid, the newest sent ≤ slot − D
//               (locked); no rendering.

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include <CLI/CLI.hpp>
#include <time.h>

#include "bench/compare/link.hpp"
#include "bench/compare/payload.hpp"
#include "bench/compare/results.hpp"
#include "bench/harness/stop_on_exit.hpp"
#include "protocol/steady_clock.hpp"

namespace {

using namespace aquapool::bench::compare;
using aquapool::bench::harness::StopOnExit;

struct PeerOptions {
  LinkOptions link;
  std::string address, role = "subscriber", ready_file, result_file, sync = "free";
  double max_seconds = 60, fps = 60, latency_budget_ms = 50;
  double phase = 0;  // free: this display's frame phase, as a fraction of the period
};

// Enough for a locked display at D up to a few seconds of 30–60 Hz states.
constexpr std::size_t kHistoryDepth = 512;
constexpr auto kPollSlice = std::chrono::milliseconds(20);

void sleep_until_ns(std::int64_t t) {
  const timespec at{static_cast<time_t>(t / 1'000'000'000), static_cast<long>(t % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, nullptr) == EINTR) {
  }
}

// What the receiving side has taken so far; filled on the receiver's thread.
class Inbox {
 public:
  explicit Inbox(PeerOptions options) : options_(std::move(options)) {}

  void take(std::span<const std::byte> payload) {
    const auto received_ns = aquapool::protocol::steady_now_ns();
    const auto header = read_payload_header(payload);
    std::lock_guard lock(mutex_);
    if (!header || payload.size() != options_.link.payload_bytes) {
      ignored_ += 1;
      return;
    }
    state_.assign(payload.begin(), payload.end());  // the state, as a node holds it
    if (!ready_) {
      std::ofstream(options_.ready_file) << "ready\n";
      ready_ = true;
    }
    if (header->phase == ComparePhase::Measured) measured_.push_back({header->sequence, received_ns - header->sent_ns});
    if (header->phase == ComparePhase::End) {
      end_ = true;
      ended_.notify_all();
    }
    history_.push_back(*header);
    if (history_.size() > kHistoryDepth) history_.pop_front();
  }

  bool ended() const {
    std::lock_guard lock(mutex_);
    return end_;
  }

  // Sleeps until the End phase arrives or `deadline_ns` (steady clock) passes.
  void wait_ended(std::int64_t deadline_ns) const {
    std::unique_lock lock(mutex_);
    const std::chrono::steady_clock::time_point deadline{std::chrono::nanoseconds(deadline_ns)};
    ended_.wait_until(lock, deadline, [this] { return end_; });
  }

  // The newest state sent at or before `latest_sent_ns`; nullopt when none is held.
  std::optional<PayloadHeader> newest_sent_by(std::int64_t latest_sent_ns) const {
    std::lock_guard lock(mutex_);
    for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
      if (it->sent_ns <= latest_sent_ns) return *it;
    }
    return std::nullopt;
  }

  SubscriberResult subscriber_result() const {
    std::lock_guard lock(mutex_);
    return {measured_, ignored_, end_};
  }

  std::uint64_t ignored() const {
    std::lock_guard lock(mutex_);
    return ignored_;
  }

 private:
  PeerOptions options_;
  mutable std::mutex mutex_;
  mutable std::condition_variable ended_;
  std::vector<std::byte> state_;
  std::deque<PayloadHeader> history_;
  std::vector<Delivery> measured_;
  std::uint64_t ignored_ = 0;
  bool ready_ = false, end_ = false;
};

int run_peer(const PeerOptions& options) {
  const auto deadline = aquapool::protocol::steady_now_ns() + static_cast<std::int64_t>(options.max_seconds * 1e9);
  Inbox inbox(options);
  auto receiver = connect_receiver(options.link, options.address, [&inbox](std::span<const std::byte> p) { inbox.take(p); });

  if (options.role == "subscriber") {
    if (receiver->delivers_on_its_own_thread()) {
      inbox.wait_ended(deadline);
    } else {
      while (!inbox.ended() && aquapool::protocol::steady_now_ns() < deadline) receiver->poll(kPollSlice);
    }
    receiver.reset();
    write_subscriber_result(options.result_file, inbox.subscriber_result());
    return inbox.ended() ? 0 : 3;
  }

  std::atomic<bool> receiving{true};
  std::string receive_error;
  std::thread receive_thread([&] {
    try {
      while (receiving) receiver->poll(kPollSlice);
    } catch (const std::exception& e) {
      receive_error = e.what();
    }
  });
  DisplayResult result;
  {
    StopOnExit stop{receiving, receive_thread};
    const auto period_ns = static_cast<std::int64_t>(1e9 / options.fps);
    const auto budget_ns = static_cast<std::int64_t>(options.latency_budget_ms * 1e6);
    const bool locked = options.sync == "locked";
    // As aquapool-node's loops: free runs at its own phase (a display without genlock;
    // the bench spreads the phases evenly, so that every system meets the same
    // geometry instead of whatever its processes' start times gave); locked presents on
    // the shared clock's grid and shows the newest state sent at or before slot − D. A
    // display that woke late shows the slot it woke in, as a missed vsync does.
    const auto phase_ns = static_cast<std::int64_t>(options.phase * static_cast<double>(period_ns));
    const auto start = aquapool::protocol::steady_now_ns();
    std::int64_t next_free = (start / period_ns + 1) * period_ns + phase_ns;
    while (!inbox.ended() && aquapool::protocol::steady_now_ns() < deadline) {
      std::int64_t slot = 0;
      if (locked) {
        sleep_until_ns((aquapool::protocol::steady_now_ns() / period_ns + 1) * period_ns);
        const auto woke = aquapool::protocol::steady_now_ns();
        slot = woke - woke % period_ns;
      } else {
        sleep_until_ns(next_free);
        slot = next_free;
        next_free += period_ns;
      }
      // Locked's choice depends on the slot only, so its frame is ready by the slot and
      // shown exactly then (as the node's present stamping does); free shows on waking.
      const auto state = inbox.newest_sent_by(locked ? slot - budget_ns : aquapool::protocol::steady_now_ns());
      const auto present = locked ? slot : aquapool::protocol::steady_now_ns();
      result.frames.push_back({slot, present, state ? state->sequence : 0, state ? state->sent_ns : 0});
    }
  }
  receiver.reset();
  if (!receive_error.empty()) throw std::runtime_error(options.link.system + " receiver: " + receive_error);
  result.ignored = inbox.ignored();
  result.saw_end = inbox.ended();
  write_display_result(options.result_file, result);
  return result.saw_end ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  PeerOptions options;
  CLI::App app{"aquapool-compare-peer: a subscriber or display process of aquapool-bench compare"};
  app.add_option("--system", options.link.system, "aquapool-tcp, aquapool-dds, redis, zeromq")->required()
      ->check(CLI::IsMember(compare_systems()));
  app.add_option("--address", options.address, "where the bench's publishing side is")->required();
  app.add_option("--payload-bytes", options.link.payload_bytes, "bytes per message")->required()
      ->check(CLI::Range(kPayloadHeaderBytes, std::size_t{64} << 20));
  app.add_option("--role", options.role, "subscriber or display")->check(CLI::IsMember({"subscriber", "display"}))
      ->capture_default_str();
  app.add_option("--ready", options.ready_file, "written once the first message arrived")->required();
  app.add_option("--result", options.result_file, "what this peer saw, written at the end")->required();
  app.add_option("--max-seconds", options.max_seconds, "hard bound on the run")->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  app.add_option("--sync", options.sync, "display: free or locked")->check(CLI::IsMember({"free", "locked"}))
      ->capture_default_str();
  app.add_option("--fps", options.fps, "display: frames per second")->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  app.add_option("--latency-budget-ms", options.latency_budget_ms, "display, locked: D")->check(CLI::Range(0.0, 5000.0))
      ->capture_default_str();
  app.add_option("--phase", options.phase, "display, free: frame phase as a fraction of the period")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option("--dds-config", options.link.dds_config, "aquapool-dds: Cyclone DDS XML")->check(CLI::ExistingFile);
  app.add_option("--work-dir", options.link.work_dir, "for logs")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return run_peer(options);
  } catch (const std::exception& e) {
    std::cerr << "aquapool-compare-peer (" << options.link.system << ", " << options.role << "): " << e.what() << "\n";
    return 1;
  }
}
