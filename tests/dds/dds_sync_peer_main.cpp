// A member process for the DDS barrier and clock tests (docs/DDS.md, "Barrier and
// clock without a server"). Talks over stdout; exits when stdin closes.
//
//   barrier: prints "member GUID", then per frame "arrive F T" just before arriving
//            and "release F FRAME VERSION MEMBERS ELAPSED_MS T" when released
//            (T: steady clock ns, one clock for every process on this host); the
//            frame numbering follows the release as aquapool-node's does, and the
//            version it reports at frame F is 10·F + --index.
//   clock:   prints "member GUID", then every --interval-ms one clock exchange as
//            "sample REFERENCE T1 T2 T3 T4" (REFERENCE: whom it measured against).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include <poll.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "client/dds/dds_transport.hpp"
#include "protocol/steady_clock.hpp"

namespace {

using namespace aquapool;

// Whether stdin closed (the test's cue), without blocking.
bool told_to_stop() {
  pollfd input{STDIN_FILENO, POLLIN, 0};
  if (poll(&input, 1, 0) <= 0) return false;
  char byte = 0;
  return read(STDIN_FILENO, &byte, 1) <= 0;
}

int run_barrier(client::DdsTransport& transport, const std::string& group, std::uint32_t members,
                std::uint64_t frames, std::uint32_t index, std::chrono::milliseconds timeout) {
  for (std::uint64_t frame = 0; (frames == 0 || frame < frames) && !told_to_stop(); ++frame) {
    const auto version = 10 * frame + index;
    const auto arrived = protocol::steady_now_ns();
    std::cout << "arrive " << frame << ' ' << arrived << '\n' << std::flush;
    const auto release = transport.barrier({group, frame, version, members}, timeout);
    const auto released = protocol::steady_now_ns();
    if (!release) return 3;
    std::cout << "release " << frame << ' ' << release->frame << ' ' << release->version << ' ' << release->members
              << ' ' << (released - arrived) / 1000000 << ' ' << released << ' ' << release->present_at_ns << '\n'
              << std::flush;
    frame = std::max(frame, release->frame);
  }
  std::cout << "done" << std::endl;
  // Stay a member (alive, not arriving) until told to go.
  while (!told_to_stop()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return 0;
}

int run_clock(client::DdsTransport& transport, std::chrono::milliseconds interval) {
  while (!told_to_stop()) {
    const auto reference = transport.clock_reference();
    try {
      const auto sample = transport.clock_ping();
      std::cout << "sample " << reference << ' ' << sample.t1 << ' ' << sample.t2 << ' ' << sample.t3 << ' '
                << sample.t4 << '\n'
                << std::flush;
    } catch (const protocol::ProtocolError& error) {
      std::cout << "failed " << reference << ' ' << protocol::error_code_name(error.code()) << '\n' << std::flush;
    }
    std::this_thread::sleep_for(interval);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("DDS barrier and clock test member");
  app.require_subcommand(1);
  std::uint32_t domain = 0;
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 230));
  std::string group = "wall";
  std::uint32_t members = 3;
  std::uint64_t frames = 0;
  std::uint32_t index = 0;
  int timeout_ms = 1000;
  auto* barrier = app.add_subcommand("barrier", "arrive at a swap barrier every frame");
  barrier->add_option("--group", group, "barrier group");
  barrier->add_option("--members", members, "members expected")->check(CLI::Range(1, 64));
  barrier->add_option("--frames", frames, "frames to run (0: until stdin closes)");
  barrier->add_option("--index", index, "this member's number, in the versions it reports")->check(CLI::Range(0, 9));
  barrier->add_option("--timeout-ms", timeout_ms, "barrier timeout")->check(CLI::Range(1, 60000));
  int interval_ms = 50;
  auto* clock = app.add_subcommand("clock", "ping the clock reference");
  clock->add_option("--interval-ms", interval_ms, "time between pings")->check(CLI::Range(1, 10000));
  CLI11_PARSE(app, argc, argv);
  // stdout is the conversation with the test.
  spdlog::set_default_logger(spdlog::stderr_color_mt("dds-peer"));

  try {
    client::TransportOptions options;
    options.dds_domain = domain;
    options.request_timeout = std::chrono::milliseconds(2000);
    client::DdsTransport transport(options);
    transport.connect();
    std::cout << "member " << transport.member() << std::endl;
    if (*barrier) return run_barrier(transport, group, members, frames, index, std::chrono::milliseconds(timeout_ms));
    return run_clock(transport, std::chrono::milliseconds(interval_ms));
  } catch (const std::exception& error) {
    std::cerr << "dds sync peer: " << error.what() << std::endl;
    return 1;
  }
}
