#include "bench/compare/run.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "bench/compare/link.hpp"
#include "bench/compare/payload.hpp"
#include "bench/harness/child_process.hpp"
#include "bench/harness/process_cpu.hpp"
#include "protocol/steady_clock.hpp"

namespace aquapool::bench::compare {

using harness::ChildProcess;
using harness::ChildSpec;
using harness::executable_dir;

namespace {

// Bounds of each step; none depends on the machine's speed for the result, only for
// whether the run completes.
constexpr auto kReadyTimeout = std::chrono::seconds(30);
constexpr auto kEndTimeout = std::chrono::seconds(5);
constexpr auto kLinkTimeout = std::chrono::milliseconds(10000);

std::string tail_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  auto s = text.str();
  if (s.size() > 400) s = "..." + s.substr(s.size() - 400);
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s.empty() ? "(no output)" : s;
}

// Sends at a fixed rate, from now or from the next multiple of the period on the
// clock; after a send that overran its slots the next one waits for the next slot
// rather than bursting, so the phase stays.
class Pacer {
 public:
  Pacer(double rate_hz, bool align_to_clock)
      : period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / rate_hz))),
        next_(std::chrono::steady_clock::now()) {
    if (align_to_clock) next_ = std::chrono::steady_clock::time_point((next_.time_since_epoch() / period_ + 1) * period_);
  }
  void wait() {
    std::this_thread::sleep_until(next_);
    next_ += period_;
    while (next_ < std::chrono::steady_clock::now()) next_ += period_;
  }

 private:
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point next_;
};

struct Peer {
  ChildProcess process;
  std::string ready_file, result_file, log_file;
};

// The CPU time of the server, this process and the peers over the measured messages.
class CpuMeter {
 public:
  CpuMeter(std::optional<int> server_pid, const std::vector<Peer>& peers) : server_pid_(server_pid), peers_(peers) {}

  void start() { before_ = sample(); }

  void stop(std::uint64_t messages, RunOutcome& outcome) const {
    const auto after = sample();
    const auto per_message = [messages](std::int64_t from, std::int64_t to, std::size_t processes) -> std::optional<double> {
      if (from < 0 || to < 0 || messages == 0 || processes == 0) return std::nullopt;
      return static_cast<double>(to - from) / 1000.0 / static_cast<double>(messages) / static_cast<double>(processes);
    };
    outcome.server_cpu_us_per_message = per_message(before_.server, after.server, 1);
    outcome.writer_cpu_us_per_message = per_message(before_.writer, after.writer, 1);
    outcome.peer_cpu_us_per_message = per_message(before_.peers, after.peers, peers_.size());
  }

 private:
  struct Sample {
    std::int64_t server = -1, writer = -1, peers = -1;  // ns; -1: not known (peers: one is gone)
  };

  Sample sample() const {
    Sample s;
    if (server_pid_) s.server = harness::process_cpu_ns(*server_pid_).value_or(-1);
    s.writer = harness::process_cpu_ns(getpid()).value_or(-1);
    std::int64_t sum = 0;
    for (const auto& peer : peers_) {
      const auto used = harness::process_cpu_ns(peer.process.pid());
      if (!used) return s;
      sum += *used;
    }
    s.peers = sum;
    return s;
  }

  std::optional<int> server_pid_;
  const std::vector<Peer>& peers_;
  Sample before_;  // at start(); stop() without it gives nothing
};

}  // namespace

RunOutcome run_with_peers(const RunPlan& plan) {
  std::filesystem::remove_all(plan.work_dir);
  std::filesystem::create_directories(plan.work_dir);
  const auto work_dir = std::filesystem::absolute(plan.work_dir).string();
  const std::uint32_t payload_bytes = plan.payload_floats * static_cast<std::uint32_t>(sizeof(float));
  LinkOptions link{plan.system, payload_bytes, work_dir, kLinkTimeout, plan.dds_config};
  auto side = start_publishing_side(link);

  const double run_seconds = static_cast<double>(plan.measured_messages + plan.warmup_messages) / plan.rate_hz;
  const double max_seconds = std::chrono::duration<double>(kReadyTimeout + kEndTimeout).count() + run_seconds + 10;
  std::vector<Peer> peers;
  for (std::uint32_t i = 0; i < plan.peers; ++i) {
    const auto stem = work_dir + "/peer-" + std::to_string(i);
    ChildSpec spec;
    spec.program = executable_dir() + "/aquapool-compare-peer";
    spec.args = {"--system", plan.system, "--address", side->address(), "--payload-bytes", std::to_string(payload_bytes),
                 "--ready", stem + ".ready", "--result", stem + ".result", "--max-seconds", std::to_string(max_seconds),
                 "--work-dir", work_dir};
    spec.args.insert(spec.args.end(), plan.peer_args.begin(), plan.peer_args.end());
    if (!plan.dds_config.empty()) spec.args.insert(spec.args.end(), {"--dds-config", plan.dds_config});
    if (plan.spread_phases) spec.args.insert(spec.args.end(), {"--phase", std::to_string(static_cast<double>(i) / plan.peers)});
    spec.log_file = stem + ".log";
    peers.push_back({ChildProcess(spec), stem + ".ready", stem + ".result", stem + ".log"});
  }

  std::vector<std::byte> payload(payload_bytes);
  std::uint64_t sequence = 0;
  auto send = [&](ComparePhase phase) {
    fill_payload(payload, {protocol::steady_now_ns(), ++sequence, phase});
    side->publish(payload);
  };
  auto fail = [&](const std::string& what, const Peer* peer) -> std::runtime_error {
    return std::runtime_error(plan.system + ": " + what + (peer ? ": " + tail_of(peer->log_file) : ""));
  };

  Pacer pacer(plan.rate_hz, plan.align_to_clock);
  const auto ready_deadline = std::chrono::steady_clock::now() + kReadyTimeout;
  for (std::uint64_t warm = 0;; ++warm) {
    std::uint32_t ready = 0;
    for (auto& peer : peers) {
      if (std::filesystem::exists(peer.ready_file)) ready += 1;
      else if (!peer.process.running()) throw fail("a peer exited before it took a message", &peer);
    }
    if (ready == peers.size() && warm >= plan.warmup_messages) break;
    if (std::chrono::steady_clock::now() > ready_deadline) {
      throw fail(std::to_string(ready) + " of " + std::to_string(peers.size()) + " peers took a message within " +
                     std::to_string(kReadyTimeout.count()) + " s",
                 nullptr);
    }
    pacer.wait();
    send(ComparePhase::WarmUp);
  }

  RunOutcome outcome;
  outcome.first_measured_sequence = sequence + 1;
  std::int64_t last_sent_ns = 0;
  const auto server_pid = side->server_pid();
  CpuMeter meter(server_pid, peers);
  for (std::uint64_t i = 0; i < plan.measured_messages; ++i) {
    pacer.wait();
    if (i == 0) meter.start();
    const auto before_ns = protocol::steady_now_ns();
    send(ComparePhase::Measured);
    last_sent_ns = protocol::steady_now_ns();
    outcome.publish_us.push_back(static_cast<double>(last_sent_ns - before_ns) / 1000.0);
    if (i == 0) outcome.first_measured_sent_ns = before_ns;
  }
  outcome.measured_seconds = static_cast<double>(last_sent_ns - outcome.first_measured_sent_ns) / 1e9;

  // End is repeated: on a system that may drop messages, one End could be lost.
  const auto end_deadline = std::chrono::steady_clock::now() + kEndTimeout;
  for (bool first_end = true;; first_end = false) {
    bool any_running = false;
    for (auto& peer : peers) any_running = peer.process.running() || any_running;
    if (!any_running || std::chrono::steady_clock::now() > end_deadline) break;
    pacer.wait();
    // A slot after the last measured send: its fan-out is counted too.
    if (first_end) meter.stop(plan.measured_messages, outcome);
    send(ComparePhase::End);
  }
  for (auto& peer : peers) {
    if (peer.process.running()) outcome.peers_stopped += 1;
    const int status = peer.process.stop();
    // 3: the peer ran out of time without End; its result is still written.
    if (status != 0 && status != 3 && !std::filesystem::exists(peer.result_file)) {
      throw fail("a peer failed with status " + std::to_string(status), &peer);
    }
    outcome.result_files.push_back(peer.result_file);
  }
  return outcome;
}

}  // namespace aquapool::bench::compare
