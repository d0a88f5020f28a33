#include "bench/faults/soak_bench.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/server_under_test.hpp"
#include "bench/harness/stats.hpp"
#include "bench/harness/stop_on_exit.hpp"
#include "bench/harness/tcp_client_options.hpp"
#include "client/client.hpp"
#include "relay/relay.hpp"

namespace aquapool::bench::faults {

using harness::Series;
using harness::Report;
using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::StopOnExit;
using harness::Table;
using harness::fixed;
using harness::summarize;
using harness::text;
using harness::tcp_client_options;

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kRequestTimeout = std::chrono::seconds(2);

// Ten seconds of every fault in turn, then over again.
constexpr const char* kSoakMix =
    "0     delay 40 30\n"
    "2000  clear\n"
    "3000  drop 0.3\n"
    "4000  clear\n"
    "5000  blackhole on\n"
    "6000  blackhole off\n"
    "7000  throttle 2000000\n"
    "8000  clear\n"
    "9000  cut\n"
    "loop  10000\n";

double resident_mb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  }
  return 0;
}

}  // namespace

int run_soak_bench(const SoakOptions& options) {
  Report report(options.out_dir, std::cout);
  const auto script = options.script.empty() ? relay::parse_fault_script(kSoakMix, "built-in soak mix")
                                             : relay::load_fault_script(options.script);
  ServerUnderTest server(ServerSpec{});
  relay::Relay relay({.target_port = server.port()});
  const std::uint32_t elements = (options.floats + 3) / 4;  // 4 floats an element

  client::Client writer(tcp_client_options(server.port(), "soak-writer", "writer", kRequestTimeout));
  const auto pool = writer.allocate("soak", protocol::PoolKind::Data, elements, 16);
  std::atomic<std::uint64_t> reconnects{0};
  std::vector<std::unique_ptr<client::Client>> subscribers;
  for (std::uint32_t i = 0; i < options.subscribers; ++i) {
    auto o = tcp_client_options(relay.port(), "soak-subscriber-" + std::to_string(i), "node", kRequestTimeout);
    o.on_connection = [&reconnects](const client::ConnectionEvent& e) {
      if (e.state == client::ConnectionState::Connected && e.reconnected) ++reconnects;
    };
    subscribers.push_back(std::make_unique<client::Client>(o));
    subscribers.back()->subscribe(subscribers.back()->attach("soak"));
  }

  std::atomic<bool> writing{true};
  std::atomic<std::uint64_t> commits{0}, failed{0};
  std::thread writer_thread([&] {
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1 / options.rate_hz));
    std::vector<std::byte> bytes(std::size_t{elements} * 16);
    auto next = Clock::now();
    for (std::uint64_t k = 1; writing; ++k) {
      const auto value = static_cast<float>(k);
      for (std::size_t i = 0; i < bytes.size(); i += 4) std::memcpy(bytes.data() + i, &value, 4);
      try {
        writer.write(pool, {{0, elements, bytes}});
        ++commits;
      } catch (const protocol::ProtocolError&) {
        ++failed;
      }
      next += period;
      std::this_thread::sleep_until(std::max(next, Clock::now() - period));
    }
  });
  StopOnExit stop_writer{writing, writer_thread};

  relay.run_script(script);
  Series memory{"aquapoold resident memory", {}, {}};
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration<double>(options.seconds);
  while (Clock::now() < deadline) {
    memory.x.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    memory.y.push_back(resident_mb(server.pid()));
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  relay.stop_script();
  relay.set_faults({});
  writing = false;
  writer_thread.join();

  // Convergence: every replica at the server's final version with its bytes.
  const auto converge_start = Clock::now();
  const auto final_version = writer.attach("soak").info_at_attach().version;
  client::Client truth_client(tcp_client_options(server.port(), "soak-truth", "node", kRequestTimeout));
  const auto truth_pool = truth_client.attach("soak");
  truth_client.subscribe(truth_pool);
  auto truth = truth_client.reader(truth_pool);
  std::vector<client::ReplicaReader> views;
  for (auto& s : subscribers) views.push_back(s->reader(s->attach("soak")));
  bool converged = false;
  while (!converged && Clock::now() < converge_start + std::chrono::seconds(30)) {
    const pools::Pool& expected = truth.acquire();
    converged = expected.version() == final_version &&
                std::all_of(views.begin(), views.end(), [&](client::ReplicaReader& view) {
                  const pools::Pool& replica = view.acquire();
                  return replica.version() == final_version && std::ranges::equal(replica.data(), expected.data());
                });
    if (!converged) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const double converge_ms = std::chrono::duration<double, std::milli>(Clock::now() - converge_start).count();

  // Flat memory: the last third's median against the first third's (after start-up).
  const auto third = std::max<std::size_t>(1, memory.y.size() / 3);
  const auto first = summarize({memory.y.begin(), memory.y.begin() + static_cast<long>(third)});
  const auto last = summarize({memory.y.end() - static_cast<long>(third), memory.y.end()});
  const auto relay_stats = relay.stats();
  Table table({"seconds", "subscribers", "floats", "rate_hz", "commits", "failed_writes", "reconnects", "cuts",
               "server_rss_first_MB", "server_rss_last_MB", "growth_%", "server_rss_max_MB", "converged",
               "converge_ms"});
  table.add_row({fixed(options.seconds, 0), std::to_string(options.subscribers), std::to_string(options.floats),
                 fixed(options.rate_hz, 0), std::to_string(commits.load()), std::to_string(failed.load()),
                 std::to_string(reconnects.load()), std::to_string(relay_stats.cuts), fixed(first.p50, 1),
                 fixed(last.p50, 1), fixed(first.p50 > 0 ? 100 * (last.p50 - first.p50) / first.p50 : 0, 1),
                 fixed(summarize(memory.y).max, 1), converged ? "yes" : "NO", fixed(converge_ms, 0)});
  report.table(text("soak: ", options.subscribers, " subscribers x ", options.floats, " floats at ", options.rate_hz,
                    " Hz behind the relay's fault mix for ", options.seconds, " s"),
               table, "soak.csv");
  Table samples({"t_s", "server_rss_mb"});
  for (std::size_t i = 0; i < memory.x.size(); ++i) samples.add_row({fixed(memory.x[i], 1), fixed(memory.y[i], 2)});
  report.csv(samples, "soak-memory.csv");
  report.plot("soak-memory.png",
              {"aquapoold memory during the soak (faults looping every 10 s)", "time (s)", "resident memory (MB)"},
              {memory});
  report.print_written();

  return converged ? 0 : 1;
}

harness::Command add_soak_command(CLI::App& app) {
  const auto options = std::make_shared<SoakOptions>();
  auto* command = app.add_subcommand("soak", "many subscribers behind a looping fault mix: memory flat, state converges");
  harness::add_seconds_option(*command, options->seconds, "how long the faults run")->check(CLI::Range(1.0, 86400.0));
  command->add_option("--subscribers", options->subscribers, "subscribers behind the relay")
      ->check(CLI::Range(1u, 200u))->capture_default_str();
  command->add_option("--floats", options->floats, "floats per commit")->check(CLI::Range(4u, 100000u))
      ->capture_default_str();
  command->add_option("--rate", options->rate_hz, "commits per second")->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  command->add_option("--script", options->script, "fault script instead of the built-in mix")
      ->check(CLI::ExistingFile);
  harness::add_out_option(*command, options->out_dir, "where the table, CSV and plot go");
  return {command, [options] { return run_soak_bench(*options); }};
}

}  // namespace aquapool::bench::faults
