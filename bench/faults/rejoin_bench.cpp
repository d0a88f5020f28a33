#include "bench/faults/rejoin_bench.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "bench/harness/child_process.hpp"
#include "bench/harness/common_options.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/server_under_test.hpp"
#include "bench/harness/stats.hpp"
#include "bench/harness/stop_on_exit.hpp"
#include "client/data_files.hpp"
#include "node/frame_tap.hpp"
#include "protocol/steady_clock.hpp"

namespace aquapool::bench::faults {

using harness::ChildProcess;
using harness::ChildSpec;
using harness::Series;
using harness::Report;
using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::StopOnExit;
using harness::Table;
using harness::executable_dir;
using harness::fixed;
using harness::summarize;
using harness::text;

namespace {

using Clock = std::chrono::steady_clock;

enum class Loss { Kill, Hang };

// Every frame one node presents, read from its tap faster than it presents.
class FrameRecorder {
 public:
  void watch(const std::string& tap) {
    std::lock_guard lock(mutex_);
    tap_name_ = tap;
    reader_.reset();
  }
  void poll() {
    std::lock_guard lock(mutex_);
    if (!reader_) {
      try {
        reader_ = std::make_unique<node::FrameTapReader>(tap_name_);
      } catch (const std::runtime_error&) {
        return;  // not created yet
      }
    }
    const auto frame = reader_->latest();
    if (!frame || frame->info.version == 0) return;
    if (!frames_.empty() && frames_.back().frame == frame->info.frame &&
        frames_.back().present_time_ns == frame->info.present_time_ns) {
      return;
    }
    frames_.push_back(frame->info);
  }
  std::vector<node::FrameInfo> frames() {
    std::lock_guard lock(mutex_);
    return frames_;
  }

 private:
  std::mutex mutex_;
  std::string tap_name_;
  std::unique_ptr<node::FrameTapReader> reader_;
  std::vector<node::FrameInfo> frames_;
};

struct RejoinResult {
  double survivor_slots_missed_at_loss = 0;
  double survivor_slots_missed_at_return = 0;
  double first_frame_ms = -1;     // return → the returning node's first presented frame
  double in_step_frames = -1;     // return → same frame number and version as the survivor, in frame periods
  std::vector<node::FrameInfo> survivor, returning;
};

// The largest gap between presents in [from, to), in frame slots missed.
double slots_missed(const std::vector<node::FrameInfo>& frames, std::int64_t from, std::int64_t to, double period_ns) {
  double worst = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    if (frames[i].present_time_ns < from || frames[i - 1].present_time_ns >= to) continue;
    const double gap = static_cast<double>(frames[i].present_time_ns - frames[i - 1].present_time_ns);
    worst = std::max(worst, gap / period_ns - 1);
  }
  return std::max(0.0, std::round(worst));
}

ChildSpec node_spec(const RejoinOptions& options, const std::string& address, const std::string& tap, int index) {
  ChildSpec n;
  n.program = executable_dir() + "/aquapool-node";
  n.args = {"--server", address, "--scene", options.scene.string(), "--sync", "barrier", "--size", "160x120",
            "--fps", std::to_string(options.fps), "--tap", tap, "--name", "rejoin-node-" + std::to_string(index),
            "--barrier-members", "2", "--barrier-timeout-ms", "2000", "--log-level", "warn"};
  return n;
}

RejoinResult run_once(const RejoinOptions& options, Loss loss, int run) {
  ServerSpec spec;
  spec.extra_args = {"--barrier-timeout", std::to_string(options.barrier_timeout_ms), "--barrier-present-lead-ms", "20"};
  ServerUnderTest server(spec);
  const std::string address = "127.0.0.1:" + std::to_string(server.port());
  ChildSpec animator;
  animator.program = executable_dir() + "/aquapool-animator";
  animator.args = {"--server", address, "--rate", std::to_string(options.update_hz), "--objects", "1"};
  ChildProcess animator_process(animator);

  const std::string id = std::to_string(getpid()) + "-rejoin-" + std::to_string(run);
  const auto tap0 = node::tap_name(id, "0"), tap1 = node::tap_name(id, "1"), tap1b = node::tap_name(id, "1b");
  FrameRecorder survivor, returning;
  survivor.watch(tap0);
  returning.watch(tap1);
  std::atomic<bool> recording{true};
  std::thread recorder([&] {
    while (recording) {
      survivor.poll();
      returning.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  StopOnExit stop_recorder{recording, recorder};

  ChildProcess node0(node_spec(options, address, tap0, 0));
  auto node1 = std::make_optional<ChildProcess>(node_spec(options, address, tap1, 1));
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while ((survivor.frames().size() < 30 || returning.frames().size() < 30) && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::int64_t lost_at = protocol::steady_now_ns();
  if (loss == Loss::Kill) {
    ::kill(node1->pid(), SIGKILL);
    node1->wait(std::chrono::seconds(5));
    node1.reset();
  } else {
    ::kill(node1->pid(), SIGSTOP);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(options.away_seconds));
  const std::int64_t back_at = protocol::steady_now_ns();
  if (loss == Loss::Kill) {
    returning.watch(tap1b);  // a fresh process makes a fresh tap
    node1.emplace(node_spec(options, address, tap1b, 1));
  } else {
    ::kill(node1->pid(), SIGCONT);
  }
  std::this_thread::sleep_for(std::chrono::seconds(3));

  RejoinResult result;
  result.survivor = survivor.frames();
  result.returning = returning.frames();
  const double period_ns = 1e9 / options.fps;
  result.survivor_slots_missed_at_loss = slots_missed(result.survivor, lost_at, back_at, period_ns);
  result.survivor_slots_missed_at_return = slots_missed(result.survivor, back_at, protocol::steady_now_ns(), period_ns);
  for (const auto& f : result.returning) {
    if (f.present_time_ns <= back_at) continue;
    if (result.first_frame_ms < 0) result.first_frame_ms = static_cast<double>(f.present_time_ns - back_at) / 1e6;
    const bool in_step = std::any_of(result.survivor.begin(), result.survivor.end(), [&](const node::FrameInfo& s) {
      return s.frame == f.frame && s.version == f.version;
    });
    if (in_step) {
      result.in_step_frames = static_cast<double>(f.present_time_ns - back_at) / period_ns;
      break;
    }
  }
  return result;
}

}  // namespace

int run_rejoin_bench(const RejoinOptions& options) {
  Report report(options.out_dir, std::cout);
  Table table({"loss", "runs", "fps", "barrier_timeout_ms", "survivor_missed_at_loss", "survivor_missed_at_return",
               "first_frame_ms_p50", "in_step_after_frames_p50", "in_step_after_frames_max", "never_in_step"});
  bool all_in_step = true;
  std::vector<Series> plot;
  for (const Loss loss : {Loss::Kill, Loss::Hang}) {
    const std::string name = loss == Loss::Kill ? "killed and restarted" : "hung and resumed";
    std::vector<double> at_loss, at_return, first, in_step;
    std::uint32_t never = 0;
    for (std::uint32_t run = 0; run < options.repeats; ++run) {
      std::cerr << "rejoin: " << name << ", run " << run + 1 << " of " << options.repeats << " ...\n";
      const auto r = run_once(options, loss, static_cast<int>(run) + (loss == Loss::Kill ? 0 : 1000));
      at_loss.push_back(r.survivor_slots_missed_at_loss);
      at_return.push_back(r.survivor_slots_missed_at_return);
      if (r.first_frame_ms >= 0) first.push_back(r.first_frame_ms);
      if (r.in_step_frames >= 0) {
        in_step.push_back(r.in_step_frames);
      } else {
        ++never;
        all_in_step = false;
      }
      if (run == 0) {
        const auto t0 = r.survivor.empty() ? 0 : r.survivor.front().present_time_ns;
        for (const auto* frames : {&r.survivor, &r.returning}) {
          Series s{name + (frames == &r.survivor ? ": survivor" : ": returning node"), {}, {}};
          // The time since the node's previous present: a loss shows as a spike.
          for (std::size_t i = 1; i < frames->size(); ++i) {
            s.x.push_back(static_cast<double>((*frames)[i].present_time_ns - t0) / 1e9);
            s.y.push_back(static_cast<double>((*frames)[i].present_time_ns - (*frames)[i - 1].present_time_ns) / 1e6);
          }
          plot.push_back(std::move(s));
        }
      }
    }
    table.add_row({name, std::to_string(options.repeats), fixed(options.fps, 0), std::to_string(options.barrier_timeout_ms),
                   fixed(summarize(at_loss).p50, 0), fixed(summarize(at_return).p50, 0), fixed(summarize(first).p50, 0),
                   fixed(summarize(in_step).p50, 1), fixed(summarize(in_step).max, 1), std::to_string(never)});
  }
  report.table(text("hot rejoin in barrier mode: 2 nodes at ", options.fps, " fps, one lost for ",
                    options.away_seconds, " s (medians over runs; 'missed' = frame slots the survivor did not present)"),
               table, "rejoin.csv");
  report.plot("rejoin-frames.png",
              {"Present intervals, one node lost and back (first run)", "time (s)",
               "interval since the previous frame (ms)"},
              plot);
  report.print_written();

  return all_in_step ? 0 : 1;
}

harness::Command add_rejoin_command(CLI::App& app) {
  const auto options = std::make_shared<RejoinOptions>();
  options->scene = client::data_file("scenes/fan.json");
  auto* command = app.add_subcommand("rejoin", "barrier-mode frames lost when a node dies or hangs and returns");
  command->add_option("--repeats", options->repeats, "runs per kind of loss")->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  command->add_option("--fps", options->fps, "node refresh rate")->check(CLI::Range(1.0, 240.0))->capture_default_str();
  command->add_option("--barrier-timeout-ms", options->barrier_timeout_ms, "aquapoold --barrier-timeout")
      ->check(CLI::Range(10u, 10000u))->capture_default_str();
  command->add_option("--away", options->away_seconds, "seconds between loss and return")
      ->check(CLI::Range(0.1, 60.0))->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where the CSV and plot go");
  return {command, [options] { return run_rejoin_bench(*options); }};
}

}  // namespace aquapool::bench::faults
