#include "bench/dds/multihost_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include <sys/mman.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "bench/harness/bridged_hosts.hpp"
#include "bench/harness/child_process.hpp"
#include "bench/harness/common_options.hpp"
#include "bench/harness/remote_host.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/stats.hpp"
#include "client/data_files.hpp"
#include "client/transport_cli.hpp"
#include "node/frame_tap.hpp"

namespace aquapool::bench::dds {

using harness::BridgedHosts;
using harness::ChildProcess;
using harness::ChildSpec;
using harness::RemoteHost;
using harness::Report;
using harness::Series;
using harness::Table;
using harness::executable_dir;
using harness::fixed;
using harness::reap_children_on_signal;
using harness::summarize;
using harness::text;

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(20);
constexpr double kFirstFrameLimitSeconds = 60;  // OSMesa start-up on a loaded machine

// SIGINT/SIGTERM end the run through the normal path, so the namespaces go too.
std::atomic<bool> interrupted{false};
extern "C" void interrupt_run(int) { interrupted = true; }

class InterruptGuard {
 public:
  InterruptGuard() {
    struct sigaction action {};
    action.sa_handler = interrupt_run;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
  }
  ~InterruptGuard() { reap_children_on_signal(); }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// steady_clock is CLOCK_MONOTONIC, the clock of the taps' present times.
std::int64_t monotonic_ns(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

// One life of a render node: its process and its frame tap (a fresh tap name per
// life, so a reader never maps the ring of a killed predecessor), and every frame the
// bench saw it present. The ring holds 250 ms of frames and is polled every 20 ms, so
// none is missed; a node's frame number is no count of frames (a barrier node takes up
// the group's numbering), the present times are.
struct NodeLife {
  std::string tap;
  std::uint32_t node = 0;
  std::unique_ptr<ChildProcess> process;
  std::unique_ptr<node::FrameTapReader> reader;
  std::optional<node::FrameInfo> newest;
  std::vector<std::int64_t> presented_ns;  // CLOCK_MONOTONIC, of frames drawn from a real version
  Series timeline;  // a point at the node's lane for every presented frame

  void poll(double seconds_since_start) {
    if (!reader) {
      try {
        reader = std::make_unique<node::FrameTapReader>(tap);
      } catch (const std::runtime_error&) {
        return;  // not created yet
      }
    }
    for (const auto& info : reader->recent_infos()) {
      if (newest && info.present_time_ns <= newest->present_time_ns) continue;
      newest = info;
      if (info.version == 0) continue;
      presented_ns.push_back(info.present_time_ns);
      timeline.x.push_back(seconds_since_start);
      timeline.y.push_back(static_cast<double>(node));
    }
  }

  // Frames presented in (from, to] and the longest time without one there, from `from`.
  std::pair<std::uint64_t, std::int64_t> presented_between(std::int64_t from, std::int64_t to) const {
    std::uint64_t count = 0;
    std::int64_t previous = from, longest_gap = 0;
    for (const auto t : presented_ns) {
      if (t <= from || t > to) continue;
      ++count;
      longest_gap = std::max(longest_gap, t - previous);
      previous = t;
    }
    return {count, std::max(longest_gap, to - previous)};
  }
};

struct Cycle {
  std::uint32_t victim = 0;
  double away_s = 0;
  std::uint64_t version_at_restart = 0;
  double rejoin_ms = -1;  // -1: not within the limit
  std::uint64_t survivor_frames_missed = 0;  // the worst survivor: frames due at fps minus frames presented
  double survivor_longest_stall_ms = 0;      // the worst survivor's longest time without a new frame
  std::uint64_t survivor_versions_gained = 0;  // the slowest survivor's version advance while the victim was away
  bool survivors_advanced = true;
};

class MultihostRun {
 public:
  MultihostRun(const MultihostOptions& o, BridgedHosts& hosts) : o_(o), hosts_(hosts), start_(Clock::now()) {
    flags_.transport = "dds";
    flags_.dds_domain = o.dds_domain;
    flags_.dds_config = "lan";
    std::filesystem::create_directories(o.out_dir / "logs");
    ChildSpec animator;
    animator.program = executable_dir() + "/aquapool-animator";
    animator.args = {"--rate", std::to_string(o.update_hz), "--pool", "fan", "--objects", "1"};
    append_transport(animator.args);
    animator.netns = hosts.netns(0);
    animator.log_file = (o.out_dir / "logs" / "animator.log").string();
    animator_ = std::make_unique<ChildProcess>(animator);
    lives_.resize(o.nodes);
    for (std::uint32_t i = 0; i < o.nodes; ++i) start_node(i);
  }

  ~MultihostRun() {
    for (auto& lives : lives_) {
      for (auto& life : lives) {
        if (life.process) life.process->stop();
        shm_unlink(("/" + life.tap).c_str());  // a killed node leaves its ring behind
      }
    }
  }

  MultihostRun(const MultihostRun&) = delete;
  MultihostRun& operator=(const MultihostRun&) = delete;

  // Every node shows a frame drawn from a real version; throws naming the one that does not.
  void wait_until_all_draw() {
    const auto deadline = Clock::now() + std::chrono::duration<double>(kFirstFrameLimitSeconds);
    for (std::uint32_t i = 0; i < o_.nodes; ++i) {
      for (;;) {
        sample();
        const auto& info = current(i).newest;
        if (info && info->version > 0) break;
        if (!current(i).process->running()) throw std::runtime_error("node " + std::to_string(i) + " exited early" + see_log(i));
        if (Clock::now() > deadline) throw std::runtime_error("node " + std::to_string(i) + " drew no version in time" + see_log(i));
        pause();
      }
    }
  }

  // Samples every live tap for `seconds`.
  void watch_for(double seconds) {
    const auto until = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < until) {
      sample();
      pause();
    }
  }

  Cycle kill_and_restart(std::uint32_t victim) {
    Cycle cycle;
    cycle.victim = victim;
    std::map<std::uint32_t, node::FrameInfo> before;
    for (std::uint32_t i = 0; i < o_.nodes; ++i) {
      if (i == victim) continue;
      const auto& info = current(i).newest;
      if (!info) throw std::runtime_error("node " + std::to_string(i) + " has no frame before the kill");
      before[i] = *info;
    }
    kill(current(victim).process->pid(), SIGKILL);
    current(victim).process->stop();
    const auto killed_at = Clock::now();
    watch_for(o_.away_seconds);
    cycle.away_s = seconds_since(killed_at);
    const std::int64_t from_ns = monotonic_ns(killed_at), to_ns = monotonic_ns(Clock::now());

    cycle.survivor_versions_gained = ~std::uint64_t{0};
    for (const auto& [i, was] : before) {
      const auto& now = current(i).newest;
      const auto [presented, stall_ns] = current(i).presented_between(from_ns, to_ns);
      const bool drawing = now && presented > 0 && now->version > was.version && current(i).process->running();
      if (!drawing) {
        std::cerr << "multihost: node " << i << " stopped drawing while node " << victim << " was away\n";
        cycle.survivors_advanced = false;
        cycle.survivor_versions_gained = 0;
        continue;
      }
      const auto due = static_cast<std::uint64_t>(static_cast<double>(to_ns - from_ns) / 1e9 * o_.fps + 0.5);
      cycle.survivor_frames_missed = std::max(cycle.survivor_frames_missed, due > presented ? due - presented : 0);
      cycle.survivor_longest_stall_ms = std::max(cycle.survivor_longest_stall_ms, static_cast<double>(stall_ns) / 1e6);
      cycle.survivor_versions_gained = std::min(cycle.survivor_versions_gained, now->version - was.version);
    }

    for (const auto& [i, was] : before) {
      if (const auto& now = current(i).newest) cycle.version_at_restart = std::max(cycle.version_at_restart, now->version);
    }
    start_node(victim);
    const auto restarted_at = Clock::now();
    const auto deadline = restarted_at + std::chrono::duration<double>(o_.rejoin_limit_seconds);
    while (Clock::now() < deadline) {
      sample();
      const auto& info = current(victim).newest;
      if (info && info->version >= cycle.version_at_restart) {
        cycle.rejoin_ms = 1000 * seconds_since(restarted_at);
        break;
      }
      if (!current(victim).process->running()) break;
      pause();
    }
    return cycle;
  }

  std::vector<Series> timelines() const {
    std::vector<Series> out;
    for (const auto& lives : lives_) {
      for (const auto& life : lives) out.push_back(life.timeline);
    }
    return out;
  }

 private:
  const MultihostOptions& o_;
  BridgedHosts& hosts_;
  Clock::time_point start_;
  client::TransportFlags flags_;
  std::unique_ptr<ChildProcess> animator_;
  std::vector<std::vector<NodeLife>> lives_;  // [node][life]

  NodeLife& current(std::uint32_t i) { return lives_.at(i).back(); }

  void append_transport(std::vector<std::string>& args) const {
    const auto more = client::transport_args(flags_, "");
    args.insert(args.end(), more.begin(), more.end());
  }

  std::string see_log(std::uint32_t i) const {
    return "; see " + (o_.out_dir / "logs" / ("node-" + std::to_string(i) + "-" + std::to_string(lives_.at(i).size()) + ".log")).string();
  }

  void start_node(std::uint32_t i) {
    auto& lives = lives_.at(i);
    const std::string life = std::to_string(lives.size() + 1);
    NodeLife& next = lives.emplace_back();
    next.node = i;
    next.tap = node::tap_name("multihost-" + std::to_string(getpid()), std::to_string(i) + "-" + life);
    next.timeline.title = "node " + std::to_string(i) + (lives.size() > 1 ? " (restart " + std::to_string(lives.size() - 1) + ")" : "");
    ChildSpec n;
    n.program = executable_dir() + "/aquapool-node";
    // No one publishes display geometry here; an empty --pipe-pool spares each node
    // the request timeout it would wait to find that out, so the rejoin time is DDS's.
    n.args = {"--scene", o_.scene.string(), "--pipe-pool", "", "--sync", o_.sync, "--fps", std::to_string(o_.fps), "--size", "160x120",
              "--tap", next.tap, "--name", "multihost-node-" + std::to_string(i), "--barrier-members",
              std::to_string(o_.nodes)};
    append_transport(n.args);
    n.netns = hosts_.netns(1 + i);
    n.log_file = (o_.out_dir / "logs" / ("node-" + std::to_string(i) + "-" + life + ".log")).string();
    next.process = std::make_unique<ChildProcess>(n);
  }

  void sample() {
    const double t = seconds_since(start_);
    for (auto& lives : lives_) {
      auto& life = lives.back();
      if (life.process && life.process->running()) life.poll(t);
    }
  }

  static void pause() {
    if (interrupted) throw std::runtime_error("interrupted");
    std::this_thread::sleep_for(kPoll);
  }
};

}  // namespace

int run_multihost(const MultihostOptions& o) {
  std::string reason;
  if (!RemoteHost::available(reason)) {
    std::cout << "multihost: skipped: " << reason << "\n";
    return kMultihostSkipped;
  }
  if (o.sync != "free" && o.sync != "locked" && o.sync != "barrier") {
    throw std::invalid_argument("--sync " + o.sync + ": the multi-host run takes free, locked or barrier");
  }
  if (o.nodes < 2) throw std::invalid_argument("--nodes: a kill needs survivors, so at least 2");
  interrupted = false;
  InterruptGuard guard;
  std::vector<std::string> hosts{"anim"};
  for (std::uint32_t i = 0; i < o.nodes; ++i) hosts.push_back("n" + std::to_string(i));
  // Subnet 10.207.0.0/24 and the aqp-ddscli- prefix are this run's alone (docs/DDS.md).
  BridgedHosts network("aqp-ddscli", "10.207.0", hosts);
  std::cout << "multihost: animator in " << network.netns(0) << " (" << network.address(0) << "), " << o.nodes
            << " nodes in " << network.netns(1) << ".. on one bridge; DDS domain " << o.dds_domain
            << " with --dds-config lan; no aquapoold\n";

  Report report(o.out_dir, std::cout);
  MultihostRun run(o, network);
  run.wait_until_all_draw();
  run.watch_for(1.0);

  Table table({"cycle", "killed", "away_s", "survivors_advanced", "survivor_frames_missed",
               "survivor_longest_stall_ms", "survivor_versions_gained", "version_at_restart", "rejoin_ms"});
  std::vector<double> rejoin_ms, missed;
  int failures = 0;
  for (std::uint32_t r = 0; r < o.repeats; ++r) {
    const auto c = run.kill_and_restart(r % o.nodes);
    if (!c.survivors_advanced) ++failures;
    if (c.rejoin_ms < 0) {
      std::cerr << "multihost: node " << c.victim << " did not show version " << c.version_at_restart << " within "
                << o.rejoin_limit_seconds << " s of its restart\n";
      ++failures;
    } else {
      rejoin_ms.push_back(c.rejoin_ms);
    }
    missed.push_back(static_cast<double>(c.survivor_frames_missed));
    table.add_row({std::to_string(r + 1), "node " + std::to_string(c.victim), fixed(c.away_s, 2),
                   c.survivors_advanced ? "yes" : "NO", std::to_string(c.survivor_frames_missed),
                   fixed(c.survivor_longest_stall_ms, 0),
                   std::to_string(c.survivor_versions_gained), std::to_string(c.version_at_restart),
                   c.rejoin_ms < 0 ? "-" : fixed(c.rejoin_ms, 0)});
    run.watch_for(1.0);
  }

  report.table(text("DDS multi-host, ", o.nodes, " nodes (", o.sync, ", ", o.fps, " fps), animator at ", o.update_hz,
                    " Hz; rejoin = restart to a frame of the version current at the restart"),
               table, "multihost.csv");
  const auto rejoin = summarize(rejoin_ms);
  const auto miss = summarize(missed);
  std::cout << "rejoin median " << fixed(rejoin.p50, 0) << " ms (max " << fixed(rejoin.max, 0)
            << " ms); survivor frames missed per kill: median " << fixed(miss.p50, 0) << ", max " << fixed(miss.max, 0)
            << "\n";
  // A lane per node, a point per fresh frame: a kill is a gap in one lane that lasts
  // until the restarted node draws again, while the other lanes go on.
  report.plot("multihost-frames.png",
              {"DDS multi-host (" + o.sync + "): frames each node presented; one node killed and restarted per cycle",
               "seconds since the run began", "node"},
              run.timelines());
  report.print_written();

  if (failures > 0) std::cout << "multihost: FAILED (" << failures << " check(s)); logs in " << (o.out_dir / "logs").string() << "\n";
  return failures == 0 ? 0 : 1;
}

harness::Command add_multihost_command(CLI::App& app) {
  const auto options = std::make_shared<MultihostOptions>();
  options->scene = client::data_file("scenes/fan.json");
  auto* command = app.add_subcommand(
      "multihost", "DDS, no server: nodes in namespaces on a bridge; kill one, the others go on; restart it, it rejoins");
  command->add_option("--nodes", options->nodes, "render nodes, one namespace each")->check(CLI::Range(2u, 16u))
      ->capture_default_str();
  command->add_option("--sync", options->sync, "free | locked | barrier")
      ->check(CLI::IsMember({"free", "locked", "barrier"}))
      ->capture_default_str();
  command->add_option("--repeats", options->repeats, "kill-and-restart cycles")->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  command->add_option("--away", options->away_seconds, "seconds between the kill and the restart")
      ->check(CLI::Range(0.1, 60.0))->capture_default_str();
  command->add_option("--fps", options->fps, "node refresh rate")->check(CLI::Range(1.0, 240.0))->capture_default_str();
  command->add_option("--rate", options->update_hz, "animator commits per second")->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  command->add_option("--rejoin-limit", options->rejoin_limit_seconds, "seconds a restarted node may take")
      ->check(CLI::Range(1.0, 600.0))->capture_default_str();
  command->add_option("--dds-domain", options->dds_domain, "DDS domain inside the namespaces")
      ->check(CLI::Range(0u, 230u))->capture_default_str();
  command->add_option("--scene", options->scene, "scene the nodes draw")->check(CLI::ExistingFile)->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where the table, CSV, plot and logs go");
  return {command, [options] { return run_multihost(*options); }};
}

}  // namespace aquapool::bench::dds
