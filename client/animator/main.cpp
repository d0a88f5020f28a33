// aquapool-animator: the AQUA paper's server-side animation. Turns N fans at a constant
// angular velocity and commits their angles to a data pool at a fixed update rate;
// each commit is stamped (present_at) with the server-clock time its angles belong
// to, which `locked` render nodes use to agree on what to draw.

#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "client/client.hpp"
#include "client/stop_signal.hpp"
#include "client/transport_cli.hpp"
#include "pools/elements.hpp"
#include "protocol/rate_grid.hpp"

int main(int argc, char** argv) {
  using namespace aquapool;
  CLI::App app{"aquapool-animator: turns fans and commits their angles at a fixed rate"};
  client::TransportFlags transport;
  std::string pool_name = "fan";
  std::uint32_t objects = 1;
  std::uint32_t element_floats = 16;
  double rate_hz = 30;
  double speed_deg_per_s = 360;
  double seconds = 0;
  client::add_transport_options(app, transport);
  app.add_option("--pool", pool_name, "data pool the angles go to")->capture_default_str();
  app.add_option("--objects", objects, "number of fans (one data element each)")
      ->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  app.add_option("--element-floats", element_floats, "floats per data element (16: one 4x4 transform)")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str();
  app.add_option("--rate", rate_hz, "commits per second")->check(CLI::Range(0.1, 1000.0))->capture_default_str();
  app.add_option("--speed", speed_deg_per_s, "angular velocity, degrees per second")->capture_default_str();
  app.add_option("--seconds", seconds, "stop after this long (0: run until SIGTERM)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  client::stop_on_signals();
  try {
    auto options = client::client_options(transport);
    options.client_name = "aquapool-animator";
    options.role = "writer";
    client::Client client(options);
    const auto pool = client.allocate(pool_name, protocol::PoolKind::Data, objects, element_floats * 4);

    // Commits fall on the rate's instants of the server's clock, so every run at one
    // rate samples the animation at the same phases, and locked nodes whose display
    // rate the rate divides find a commit exactly at their slots (protocol/rate_grid.hpp).
    const protocol::RateGrid ticks(rate_hz);
    std::int64_t tick = ticks.index_at_or_after(client.server_now_ns() + 1);
    const std::int64_t end_ns = seconds > 0 ? client.server_now_ns() + static_cast<std::int64_t>(seconds * 1e9) : 0;
    std::vector<float> values(std::size_t{objects} * element_floats, 0.0f);
    std::uint64_t commits = 0;
    while (!client::stop_requested) {
      const std::int64_t sample_ns = ticks.at(tick);
      if (end_ns != 0 && sample_ns > end_ns) break;
      const std::int64_t wait_ns = sample_ns - client.server_now_ns();
      if (wait_ns > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait_ns));
      const double angle = std::fmod(speed_deg_per_s * static_cast<double>(sample_ns) / 1e9, 360.0);
      for (std::uint32_t i = 0; i < objects; ++i) values[std::size_t{i} * element_floats] = static_cast<float>(angle);
      protocol::ElementRange range{0, objects, pools::encode_floats(values)};
      client.write(pool, {std::move(range)}, sample_ns);
      ++commits;
      ++tick;
      // A late writer skips samples instead of bunching them up.
      const std::int64_t behind = ticks.index_at_or_after(client.server_now_ns() + 1);
      if (behind > tick) tick = behind;
    }
    spdlog::info("animator: {} commits to '{}' ({} fans at {} Hz)", commits, pool_name, objects, rate_hz);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "aquapool-animator: " << e.what() << "\n";
    return 1;
  }
}
