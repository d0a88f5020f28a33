#include "bench/faults/snow_rejoin_bench.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "bench/harness/child_process.hpp"
#include "bench/harness/common_options.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/server_under_test.hpp"
#include "bench/harness/stats.hpp"
#include "bench/harness/tcp_client_options.hpp"
#include "client/client.hpp"
#include "client/data_files.hpp"
#include "node/checkpoint_keeper.hpp"
#include "node/frame_tap.hpp"
#include "pools/elements.hpp"
#include "pools/journal_format.hpp"
#include "render/scene_file.hpp"
#include "render/world.hpp"

namespace aquapool::bench::faults {

using harness::ChildProcess;
using harness::ChildSpec;
using harness::Report;
using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::Table;
using harness::executable_dir;
using harness::fixed;
using harness::text;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A journal snapshot holding one data pool, `name`, at `version`: aquapoold started on
// it serves the tick pool as if `version` commits had been made.
void write_snapshot(const std::filesystem::path& dir, const std::string& name, std::uint64_t version) {
  std::filesystem::create_directories(dir);
  protocol::Bytes file(pools::file_magic(pools::FileKind::Snapshot).begin(),
                       pools::file_magic(pools::FileKind::Snapshot).end());
  pools::PoolState pool;
  pool.info = {.pool_id = 1, .name = name, .kind = protocol::PoolKind::Data, .element_size = 64, .element_count = 1,
               .version = version};
  pool.data.assign(64, std::byte{0});
  pool.element_versions = {version};
  pools::append_record(pool, file);
  pools::append_record(pools::SnapshotEnd{.pool_count = 1}, file);
  std::ofstream(dir / "snapshot.aqps", std::ios::binary)
      .write(reinterpret_cast<const char*>(file.data()), static_cast<std::streamsize>(file.size()));
}

ChildSpec node_spec(const SnowRejoinOptions& o, const std::string& address, const std::string& tap,
                    const std::string& name, std::vector<std::string> extra, const std::filesystem::path& log) {
  ChildSpec n;
  n.program = executable_dir() + "/aquapool-node";
  n.args = {"--server", address, "--scene", o.scene.string(), "--pipe-pool", "", "--size",
            std::to_string(o.width) + "x" + std::to_string(o.height), "--fps", "30", "--tap", tap, "--name", name};
  n.args.insert(n.args.end(), extra.begin(), extra.end());
  n.log_file = log.string();
  return n;
}

// From starting a node to the first frame it presents at `tick` (seconds), and that
// frame; nullopt if none came within `bound`.
struct Drawn {
  double seconds = 0;
  node::TappedFrame frame;
};
std::optional<Drawn> start_and_wait(const ChildSpec& spec, std::unique_ptr<ChildProcess>& process,
                                    const std::string& tap, std::uint64_t tick, std::chrono::seconds bound) {
  const auto start = Clock::now();
  process = std::make_unique<ChildProcess>(spec);
  std::unique_ptr<node::FrameTapReader> reader;
  while (Clock::now() - start < bound && process->running()) {
    if (!reader) {
      try {
        reader = std::make_unique<node::FrameTapReader>(tap);
      } catch (const std::runtime_error&) {
      }  // not created yet
    }
    if (reader) {
      const auto infos = reader->recent_infos();
      if (std::any_of(infos.begin(), infos.end(), [&](const node::FrameInfo& i) { return i.tick == tick; })) {
        const double seconds = seconds_since(start);
        auto frame = reader->latest();
        if (frame && frame->info.tick == tick) return Drawn{seconds, std::move(*frame)};
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return std::nullopt;
}

// Serialising and loading one checkpoint in this process, medians of `runs`: the
// first is what the writer's frame loop pays; the writes to the server are off it.
struct Cost {
  std::size_t bytes = 0;
  double save_ms = 0, restore_ms = 0;
};
Cost checkpoint_cost(const SnowRejoinOptions& o, std::uint64_t tick, int runs) {
  render::World world(render::load_scene(o.scene));
  world.step({.tick = tick, .data = {}});
  std::vector<double> save, restore;
  std::vector<std::byte> bytes;
  for (int i = 0; i < runs; ++i) {
    auto start = Clock::now();
    bytes = world.save_checkpoint();
    save.push_back(seconds_since(start) * 1e3);
    render::World fresh(render::load_scene(o.scene));
    start = Clock::now();
    fresh.restore_checkpoint(bytes);
    restore.push_back(seconds_since(start) * 1e3);
  }
  return {bytes.size(), harness::summarize(save).p50, harness::summarize(restore).p50};
}

}  // namespace

int run_snow_rejoin_bench(const SnowRejoinOptions& o) {
  Report report(o.out_dir, std::cout);
  const render::World probe(render::load_scene(o.scene));
  if (!probe.has_checkpoint_state()) throw std::invalid_argument(o.scene.string() + " has no stateful simulation to checkpoint");
  const std::string tick_pool = probe.data_pools().front();
  const std::string checkpoint_pool = node::default_checkpoint_pool(probe.scene().name);

  const auto journal = o.out_dir / "journal";
  std::filesystem::remove_all(journal);
  write_snapshot(journal, tick_pool, o.tick);
  ServerSpec spec;
  spec.extra_args = {"--journal-dir", journal.string(), "--fsync", "never"};
  ServerUnderTest server(spec);
  const std::string address = "127.0.0.1:" + std::to_string(server.port());
  client::Client admin(harness::tcp_client_options(server.port(), "snow-rejoin", "admin", std::chrono::seconds(10)));

  const std::string id = std::to_string(getpid()) + "-snow-rejoin";
  const auto writer_tap = node::tap_name(id, "writer"), restarted_tap = node::tap_name(id, "restarted");
  std::unique_ptr<ChildProcess> writer, restarted;
  // Replaying hours of snow from 0 on a loaded machine takes minutes.
  const auto bound = std::chrono::seconds(1800);
  std::cerr << "snow-rejoin: a node without a checkpoint replays ticks 0 to " << o.tick << " ...\n";
  const auto cold = start_and_wait(node_spec(o, address, writer_tap, "writer", {"--checkpoint-every", std::to_string(o.every)},
                                             o.out_dir / "writer.log"),
                                   writer, writer_tap, o.tick, bound);
  if (!cold) throw std::runtime_error("the writer never drew tick " + std::to_string(o.tick) + " (see writer.log)");

  // Its checkpoint of the late tick reaches the server beside its frame loop.
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  for (;;) {
    try {
      if (admin.attach(checkpoint_pool).info_at_attach().version > 0) break;
    } catch (const protocol::ProtocolError&) {
    }  // not allocated yet
    if (Clock::now() > deadline) throw std::runtime_error("no checkpoint written to " + checkpoint_pool);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // On to the tick before the writer's next multiple of `every`: the most a restart
  // can replay (every − 1 ticks when the late tick is a multiple, as 288,000 is).
  const std::uint64_t late = (o.tick / o.every + 1) * o.every - 1;
  const auto ticks = admin.attach(tick_pool);
  const std::vector<float> element(16, 0.0f);
  while (admin.write_element(ticks, 0, pools::encode_floats(element)).version < late) {
  }
  std::cerr << "snow-rejoin: a node with the checkpoint of tick " << o.tick << " replays to " << late << " ...\n";
  const auto warm = start_and_wait(node_spec(o, address, restarted_tap, "restarted", {}, o.out_dir / "restarted.log"),
                                   restarted, restarted_tap, late, bound);
  if (!warm) throw std::runtime_error("the restarted node never drew tick " + std::to_string(late) + " (see restarted.log)");
  // The writer, which simulated every tick from 0, at the same tick: its neighbour.
  std::optional<node::TappedFrame> neighbour;
  node::FrameTapReader writer_reader(writer_tap);
  for (const auto stop = Clock::now() + std::chrono::seconds(120); Clock::now() < stop; ) {
    neighbour = writer_reader.latest();
    if (neighbour && neighbour->info.tick == late) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const bool same_pixels = neighbour && neighbour->info.tick == late && neighbour->rgba == warm->frame.rgba;
  restarted->stop();
  writer->stop();

  const auto hours = [&](std::uint64_t tick) {
    for (const auto& e : probe.scene().effects) {
      if (e.type == "snowfall") return fixed(static_cast<double>(tick) * e.params.value("seconds_per_tick", 0.1) / 3600, 2);
    }
    return std::string("?");
  };
  const Cost cost = checkpoint_cost(o, std::min<std::uint64_t>(o.tick, 3000), 20);
  Table table({"restart", "late_tick", "simulated_hours", "ticks_replayed", "restart_to_right_frame_s",
               "same_pixels_as_neighbour"});
  table.add_row({"without checkpoint", std::to_string(o.tick), hours(o.tick), std::to_string(o.tick),
                 fixed(cold->seconds, 2), "-"});
  table.add_row({"with checkpoint", std::to_string(late), hours(late), std::to_string(late - o.tick),
                 fixed(warm->seconds, 2), same_pixels ? "yes" : "NO"});
  report.table(text("a node restarted late into ", o.scene.filename().string(), " at ", o.width, "x", o.height,
                    ": from starting the process to its first frame of the right tick (checkpoint every ", o.every,
                    " ticks; target ≤ 2 s)"),
               table, "snow-rejoin.csv");
  Table costs({"checkpoint_bytes", "save_ms_on_frame_loop", "restore_ms"});
  costs.add_row({std::to_string(cost.bytes), fixed(cost.save_ms, 3), fixed(cost.restore_ms, 3)});
  report.table("one checkpoint of the scene serialised (on the writer's frame loop) and loaded, medians of 20",
               costs, "snow-checkpoint-cost.csv");
  report.print_written();
  return same_pixels ? 0 : 1;
}

harness::Command add_snow_rejoin_command(CLI::App& app) {
  const auto options = std::make_shared<SnowRejoinOptions>();
  options->scene = client::data_file("scenes/snow.json");
  auto* command = app.add_subcommand("snow-rejoin", "time until a node restarted late into the snow draws the right frame, "
                                                    "with and without a checkpoint");
  command->add_option("--scene", options->scene, "a scene with a stateful simulation")->check(CLI::ExistingFile)
      ->capture_default_str();
  command->add_option("--tick", options->tick, "the late tick (288000: 8 simulated hours of snow.json)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100'000'000}))->capture_default_str();
  command->add_option("--every", options->every, "the writer's --checkpoint-every")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1'000'000}))->capture_default_str();
  command->add_option("--width", options->width, "frame width")->check(CLI::Range(16u, 4096u))->capture_default_str();
  command->add_option("--height", options->height, "frame height")->check(CLI::Range(16u, 4096u))->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "where the CSVs and the nodes' logs go");
  return {command, [options] { return run_snow_rejoin_bench(*options); }};
}

}  // namespace aquapool::bench::faults
