#include "bench/latency/clock_bench.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/remote_host.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/server_under_test.hpp"
#include "bench/harness/stats.hpp"
#include "bench/harness/table.hpp"
#include "client/client.hpp"

namespace aquapool::bench::latency {

using harness::RemoteHost;
using harness::Report;
using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::Summary;
using harness::Table;
using harness::fixed;
using harness::summarize;
using harness::text;

namespace {

struct ClockResult {
  Summary error_us, rtt_us;
};

ClockResult measure(const std::string& host, std::uint16_t port, const std::string& token, double seconds) {
  client::ClientOptions o;
  o.host = host;
  o.port = port;
  o.token = token;
  o.client_name = "clock-bench";
  o.clock_interval = std::chrono::milliseconds(100);
  // Both paths are on this host's one clock, which the client would take at offset 0:
  // estimate anyway, as a client on another host must, so that the error shows.
  o.clock_mode = client::ClockMode::Estimate;
  client::Client client(o);
  std::vector<double> errors, rtts;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto estimate = client.clock_estimate();
    errors.push_back(std::abs(static_cast<double>(estimate.offset_ns)) / 1000.0);
    rtts.push_back(static_cast<double>(estimate.rtt_ns) / 1000.0);
  }
  return {summarize(errors), summarize(rtts)};
}

}  // namespace

int run_clock_bench(const ClockBenchOptions& options) {
  Report report(options.out_dir, std::cout);
  Table table({"path", "samples", "error_p50_us", "error_p99_us", "error_max_us", "rtt_p50_us"});
  auto add = [&](const std::string& path, const ClockResult& r) {
    table.add_row({path, std::to_string(r.error_us.count), fixed(r.error_us.p50, 2), fixed(r.error_us.p99, 2),
                   fixed(r.error_us.max, 2), fixed(r.rtt_us.p50, 1)});
  };
  {
    ServerUnderTest server(ServerSpec{});
    add("loopback", measure("127.0.0.1", server.port(), "", options.seconds));
  }
  std::string why;
  if (RemoteHost::available(why)) {
    RemoteHost remote("aqp-clock");
    const auto token_file = options.out_dir / "clock-token";
    std::ofstream(token_file) << "clock-bench-token\n";
    ServerSpec spec;
    spec.netns = remote.netns();
    spec.listen = remote.remote_address();
    spec.extra_args = {"--token-file", token_file.string()};
    ServerUnderTest server(spec);
    add("veth (remote namespace)", measure(remote.remote_address(), server.port(), "clock-bench-token", options.seconds));
  } else {
    std::cout << "veth path skipped: " << why << "\n";
  }
  report.table(text("clock offset estimate against the true offset (0: one kernel clock), sampled every 100 ms for ",
                    options.seconds, " s"),
               table, "clock.csv");
  report.print_written();

  return 0;
}

harness::Command add_clock_command(CLI::App& app) {
  const auto options = std::make_shared<ClockBenchOptions>();
  auto* command = app.add_subcommand("clock", "error of the client's server-clock estimate");
  harness::add_seconds_option(*command, options->seconds, "how long to sample");
  harness::add_out_option(*command, options->out_dir, "where clock.csv goes");
  return {command, [options] { return run_clock_bench(*options); }};
}

}  // namespace aquapool::bench::latency
