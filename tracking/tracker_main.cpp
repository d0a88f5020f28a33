// aquapool-tracker: the tracker feeds. Writes head poses to a sensor pool from a
// seeded synthetic walk, a recorded file or UDP datagrams of a tracking system's
// bridge. Every sample is one commit stamped (time stamp and present_at) with the
// server-clock time it was taken, which is where motion-to-photon is measured from.
// Malformed lines and datagrams are counted, the first few logged; none stops a feed.

#include <chrono>
#include <fstream>
#include <iostream>
#include <random>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "client/client.hpp"
#include "client/stop_signal.hpp"
#include "client/transport_cli.hpp"
#include "tracking/replay_file.hpp"
#include "tracking/tracking_config.hpp"
#include "tracking/udp_receiver.hpp"

namespace {

using namespace aquapool;

constexpr std::size_t kLoggedMalformed = 10;

struct FeedCounts {
  std::uint64_t written = 0;
  std::uint64_t malformed = 0;

  void reject(const std::string& why) {
    if (++malformed <= kLoggedMalformed) spdlog::warn("tracker: malformed: {}", why);
  }
};

class SensorWriter {
 public:
  SensorWriter(client::Client& client, const std::string& pool, std::uint32_t sensors)
      : client_(client), pool_(client.allocate(pool, protocol::PoolKind::Sensor, sensors)) {}

  std::uint32_t sensor_count() const { return pool_.element_count(); }

  // One commit of `samples`, each stamped `timestamp_ns`.
  void write(const std::vector<tracking::Sample>& samples, std::int64_t timestamp_ns) {
    std::vector<protocol::ElementRange> ranges;
    for (const auto& s : samples) ranges.push_back({s.sensor, 1, pools::encode(tracking::to_sensor_element(s, timestamp_ns))});
    client_.write(pool_, std::move(ranges), timestamp_ns);
  }

 private:
  client::Client& client_;
  client::PoolHandle pool_;
};

bool time_left(std::int64_t end_ns, std::int64_t now_ns) { return end_ns == 0 || now_ns < end_ns; }

void run_walk(client::Client& client, SensorWriter& writer, const tracking::TrackingConfig& config, double noise_mm,
              std::int64_t end_ns, FeedCounts& counts) {
  std::vector<tracking::SyntheticWalk> walks(config.users.begin(), config.users.end());
  std::mt19937_64 random(config.seed);
  std::normal_distribution<double> noise(0, noise_mm / 1000);
  // Samples fall on multiples of the period of the server clock; the walk's time is
  // seconds since the first one, so the true path is known from the time stamp.
  const auto period_ns = static_cast<std::int64_t>(1e9 / config.rate_hz);
  std::int64_t tick = client.server_now_ns() / period_ns + 1;
  const std::int64_t start_ns = tick * period_ns;
  std::vector<tracking::Sample> samples(walks.size());
  while (!client::stop_requested) {
    const std::int64_t sample_ns = tick * period_ns;
    if (!time_left(end_ns, sample_ns)) break;
    const std::int64_t wait_ns = sample_ns - client.server_now_ns();
    if (wait_ns > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait_ns));
    for (std::uint32_t i = 0; i < walks.size(); ++i) {
      samples[i].sensor = i;
      samples[i].pose = walks[i].at(static_cast<double>(sample_ns - start_ns) * 1e-9);
      if (noise_mm > 0) samples[i].pose.position += Eigen::Vector3d(noise(random), noise(random), noise(random));
    }
    writer.write(samples, sample_ns);
    counts.written += samples.size();
    const std::int64_t behind = client.server_now_ns() / period_ns + 1;  // a late feed skips, never bunches
    tick = std::max(tick + 1, behind);
  }
}

void run_replay(client::Client& client, SensorWriter& writer, const std::string& file, std::int64_t end_ns,
                FeedCounts& counts) {
  const auto recording = tracking::load_recording(file, writer.sensor_count());
  for (const auto& why : recording.malformed) counts.reject(why);
  if (recording.samples.empty()) return;
  const std::int64_t start_ns = client.server_now_ns();
  const double first = recording.samples.front().time_s;
  for (const auto& sample : recording.samples) {
    if (client::stop_requested) break;
    const std::int64_t due_ns = start_ns + static_cast<std::int64_t>((sample.time_s - first) * 1e9);
    if (!time_left(end_ns, due_ns)) break;
    const std::int64_t wait_ns = due_ns - client.server_now_ns();
    if (wait_ns > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait_ns));
    writer.write({sample}, client.server_now_ns());
    ++counts.written;
  }
}

void run_udp(client::Client& client, SensorWriter& writer, const std::string& listen, std::uint16_t port,
             const std::string& port_file, std::int64_t end_ns, FeedCounts& counts) {
  tracking::UdpReceiver receiver(listen, port);
  spdlog::info("tracker: UDP on {}:{}", listen, receiver.port());
  if (!port_file.empty()) std::ofstream(port_file) << receiver.port() << "\n";
  std::uint64_t datagrams = 0;
  while (!client::stop_requested && time_left(end_ns, client.server_now_ns())) {
    const auto datagram = receiver.receive(std::chrono::milliseconds(100));
    if (!datagram) continue;
    ++datagrams;
    std::vector<tracking::Sample> samples;
    std::size_t start = 0;
    for (std::size_t line = 1; start < datagram->size(); ++line) {
      const auto end = std::min(datagram->find('\n', start), datagram->size());
      auto parsed = tracking::parse_sample_line(std::string_view(*datagram).substr(start, end - start),
                                                writer.sensor_count());
      if (auto* why = std::get_if<std::string>(&parsed)) {
        counts.reject("datagram " + std::to_string(datagrams) + " line " + std::to_string(line) + ": " + *why);
      } else if (auto* sample = std::get_if<tracking::Sample>(&parsed)) {
        samples.push_back(*sample);
      }
      start = end + 1;
    }
    if (samples.empty()) continue;
    writer.write(samples, client.server_now_ns());  // stamped on arrival: the bridge's clock is not ours
    counts.written += samples.size();
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aquapool-tracker: writes head poses to a sensor pool"};
  app.require_subcommand(1);
  client::TransportFlags transport;
  std::string role = "writer";
  std::string pool;
  std::uint32_t sensors = 0;
  double seconds = 0;
  client::add_transport_options(app, transport);
  app.add_option("--role", role, "role to connect as")->capture_default_str();
  app.add_option("--pool", pool, "sensor pool (default: the config's, else 'sensors')");
  app.add_option("--sensors", sensors, "sensors in the pool (default: the walk's users, else 1)")
      ->check(CLI::Range(1u, 1024u));
  app.add_option("--seconds", seconds, "stop after this long (0: until SIGTERM, or the file's end)")
      ->check(CLI::Range(0.0, 1e6))->capture_default_str();

  std::string config_file;
  double rate_hz = 0;
  double noise_mm = 0;
  std::uint64_t seed = 0;
  auto* walk = app.add_subcommand("walk", "seeded synthetic users pacing the room (the config's 'tracking' section)");
  walk->add_option("--config", config_file, "cluster config with a 'tracking' section (default: one user)")
      ->check(CLI::ExistingFile);
  walk->add_option("--rate", rate_hz, "samples per second (default: the config's rate_hz)")->check(CLI::Range(1.0, 1000.0));
  walk->add_option("--seed", seed, "overrides the config's seed");
  walk->add_option("--noise-mm", noise_mm, "Gaussian position noise, as a real tracker has")
      ->check(CLI::Range(0.0, 100.0))->capture_default_str();

  std::string replay_file;
  auto* replay = app.add_subcommand("replay", "plays a recorded tracking file in real time");
  replay->add_option("file", replay_file, "time_s,sensor,x,y,z,qx,qy,qz,qw,buttons per line")->required()
      ->check(CLI::ExistingFile);

  std::string listen = "127.0.0.1";
  std::uint16_t port = 7410;
  std::string port_file;
  auto* udp = app.add_subcommand("udp", "receives sample lines as UDP datagrams");
  udp->add_option("--listen", listen, "address to bind (loopback unless a bridge is elsewhere)")->capture_default_str();
  udp->add_option("--port", port, "UDP port (0: any free one)")->capture_default_str();
  udp->add_option("--port-file", port_file, "write the bound port here");
  CLI11_PARSE(app, argc, argv);

  client::stop_on_signals();
  FeedCounts counts;
  try {
    tracking::TrackingConfig walk_config;
    walk_config.users.emplace_back();
    if (!config_file.empty()) walk_config = tracking::load_tracking_config(config_file);
    if (rate_hz > 0) walk_config.rate_hz = rate_hz;
    if (walk->get_option("--seed")->count() > 0) {
      for (std::size_t i = 0; i < walk_config.users.size(); ++i) walk_config.users[i].seed = seed + i;
      walk_config.seed = seed;
    }
    if (pool.empty()) pool = walk_config.pool;
    if (sensors == 0) sensors = *walk ? static_cast<std::uint32_t>(walk_config.users.size()) : 1;

    auto options = client::client_options(transport);
    options.client_name = "aquapool-tracker";
    options.role = role;
    client::Client client(options);
    SensorWriter writer(client, pool, sensors);
    if (*walk && walk_config.users.size() > writer.sensor_count()) {
      throw std::runtime_error(std::to_string(walk_config.users.size()) + " users walk, but pool '" + pool + "' has " +
                               std::to_string(writer.sensor_count()) + " sensors");
    }
    const std::int64_t end_ns = seconds > 0 ? client.server_now_ns() + static_cast<std::int64_t>(seconds * 1e9) : 0;
    if (*walk) run_walk(client, writer, walk_config, noise_mm, end_ns, counts);
    if (*replay) run_replay(client, writer, replay_file, end_ns, counts);
    if (*udp) run_udp(client, writer, listen, port, port_file, end_ns, counts);
  } catch (const std::exception& e) {
    std::cerr << "aquapool-tracker: " << e.what() << "\n";
    return 1;
  }
  std::cout << "tracker: " << counts.written << " samples written, " << counts.malformed << " malformed\n";
  return 0;
}
