// aquapool-bench: the measurements behind aquapool's claims. Each subcommand starts
// what it needs (aquapoold, writers, nodes) on loopback, runs for a bounded time,
// prints a table and writes CSV (and plots) under --out.

#include <iostream>

#include <CLI/CLI.hpp>

#include "bench/coherence/cluster_run.hpp"
#include "bench/coherence/coherence_bench.hpp"
#include "bench/compare/compare_bench.hpp"
#include "bench/dds/dds_depth_bench.hpp"
#include "bench/dds/ddssync_bench.hpp"
#include "bench/dds/multihost_run.hpp"
#include "bench/faults/bad_client_bench.hpp"
#include "bench/faults/fault_bench.hpp"
#include "bench/faults/journal_bench.hpp"
#include "bench/faults/rejoin_bench.hpp"
#include "bench/faults/soak_bench.hpp"
#include "bench/harness/child_process.hpp"
#include "bench/latency/clock_bench.hpp"
#include "bench/latency/fanout_bench.hpp"
#include "bench/latency/tracking_bench.hpp"
#include "bench/scenes/droplet_bench.hpp"
#include "bench/scenes/ibl_bench.hpp"
#include "bench/scenes/snow_bench.hpp"
#include "client/transport_cli.hpp"

int main(int argc, char** argv) {
  using namespace aquapool::bench::coherence;
  using namespace aquapool::bench::compare;
  using namespace aquapool::bench::dds;
  using namespace aquapool::bench::faults;
  using namespace aquapool::bench::latency;
  using namespace aquapool::bench::scenes;
  aquapool::bench::harness::reap_children_on_signal();
  CLI::App app{"aquapool-bench: fan-out latency and frame-coherence benchmarks"};
  app.require_subcommand(1);

  FanoutOptions fanout;
  auto* fanout_cmd = app.add_subcommand("fanout", "commit-to-callback latency for 1..30 subscribers");
  fanout_cmd->add_option("--subscribers", fanout.subscribers, "subscriber counts")->capture_default_str();
  fanout_cmd->add_option("--floats", fanout.floats, "floats per commit")->capture_default_str();
  fanout_cmd->add_option("--rate", fanout.rate_hz, "commits per second")->capture_default_str();
  fanout_cmd->add_option("--seconds", fanout.seconds, "measured seconds per configuration")->capture_default_str();
  fanout_cmd->add_option("--out", fanout.out_dir, "where the CSV goes")->capture_default_str();
  aquapool::client::add_transport_choice(*fanout_cmd, fanout.transport);

  CoherenceOptions coherence;
  coherence.scene = std::string(AQUAPOOL_SOURCE_DIR) + "/scenes/fan.json";
  bool quick = false;
  auto* coherence_cmd = app.add_subcommand("coherence", "the AQUA paper's Tests A, B, C in every sync mode");
  coherence_cmd->add_option("--tests", coherence.tests, "A (remote server), B (same host), C (object count), S (30 nodes, 10,000 floats)")
      ->capture_default_str();
  coherence_cmd->add_option("--modes", coherence.modes, "free, locked, barrier")->capture_default_str();
  coherence_cmd->add_option("--rates", coherence.rates, "update rates of Tests A and B, Hz")->capture_default_str();
  coherence_cmd->add_option("--objects", coherence.objects, "shared object counts of Test C")->capture_default_str();
  coherence_cmd->add_option("--nodes", coherence.nodes, "render nodes")->check(CLI::Range(2u, 64u))
      ->capture_default_str();
  coherence_cmd->add_option("--grabs", coherence.grabs, "grabs per run (20 Hz)")->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  coherence_cmd->add_option("--fps", coherence.fps, "node refresh rate")->capture_default_str();
  coherence_cmd->add_option("--width", coherence.width, "node frame width")->check(CLI::Range(16u, 4096u))
      ->capture_default_str();
  coherence_cmd->add_option("--height", coherence.height, "node frame height")->check(CLI::Range(16u, 4096u))
      ->capture_default_str();
  coherence_cmd->add_option("--latency-budget-ms", coherence.latency_budget_ms, "locked mode's D")
      ->capture_default_str();
  coherence_cmd->add_option("--scene", coherence.scene, "scene of Tests A and B (Test C: fans-200.json beside it)")
      ->check(CLI::ExistingFile)->capture_default_str();
  coherence_cmd->add_option("--out", coherence.out_dir, "where tables, CSV and plots go")->capture_default_str();
  coherence_cmd->add_option("--repeats", coherence.repeats, "runs of each cell (median and spread); --quick: 1")
      ->check(CLI::Range(1u, 100u))->capture_default_str();
  coherence_cmd->add_option("--seed", coherence.seed, "seed of the grab instants (default: random, printed)");
  coherence_cmd->add_option("--barrier-present-lead-ms", coherence.barrier_present_lead_ms,
                            "barrier: a swap release is presented this long after it (default 5, Test S 25)")
      ->check(CLI::Range(0, 1000));
  coherence_cmd->add_option("--extra-draw-ms", coherence.extra_draw_ms, "the last node draws this much slower")
      ->check(CLI::Range(0u, 1000u))->capture_default_str();
  coherence_cmd->add_flag("--quick", quick, "Test B at 30 Hz only, every mode, one run: the README's main job");
  aquapool::client::add_transport_choice(*coherence_cmd, coherence.transport);

  ClusterOptions cluster;
  cluster.config = std::string(AQUAPOOL_SOURCE_DIR) + "/deploy/aqua-room.json";
  auto* cluster_cmd = app.add_subcommand("cluster", "start aquapoold, the animator and one node per display of a cluster config");
  cluster_cmd->add_option("--config", cluster.config, "cluster config")->check(CLI::ExistingFile)->capture_default_str();
  cluster_cmd->add_option("--seconds", cluster.seconds, "how long the nodes run")->capture_default_str();
  cluster_cmd->add_option("--fps", cluster.fps, "node refresh rate")->capture_default_str();
  cluster_cmd->add_option("--out", cluster.out_dir, "frames, logs and one PNG per display")->capture_default_str();
  aquapool::client::add_transport_choice(*cluster_cmd, cluster.transport);

  MultihostOptions multihost;
  multihost.scene = std::string(AQUAPOOL_SOURCE_DIR) + "/scenes/fan.json";
  auto* multihost_cmd = app.add_subcommand(
      "multihost", "DDS, no server: nodes in namespaces on a bridge; kill one, the others go on; restart it, it rejoins");
  multihost_cmd->add_option("--nodes", multihost.nodes, "render nodes, one namespace each")->check(CLI::Range(2u, 16u))
      ->capture_default_str();
  multihost_cmd->add_option("--sync", multihost.sync, "free | locked | barrier")
      ->check(CLI::IsMember({"free", "locked", "barrier"}))
      ->capture_default_str();
  multihost_cmd->add_option("--repeats", multihost.repeats, "kill-and-restart cycles")->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  multihost_cmd->add_option("--away", multihost.away_seconds, "seconds between the kill and the restart")
      ->check(CLI::Range(0.1, 60.0))->capture_default_str();
  multihost_cmd->add_option("--fps", multihost.fps, "node refresh rate")->check(CLI::Range(1.0, 240.0))->capture_default_str();
  multihost_cmd->add_option("--rate", multihost.update_hz, "animator commits per second")->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  multihost_cmd->add_option("--rejoin-limit", multihost.rejoin_limit_seconds, "seconds a restarted node may take")
      ->check(CLI::Range(1.0, 600.0))->capture_default_str();
  multihost_cmd->add_option("--dds-domain", multihost.dds_domain, "DDS domain inside the namespaces")
      ->check(CLI::Range(0u, 230u))->capture_default_str();
  multihost_cmd->add_option("--scene", multihost.scene, "scene the nodes draw")->check(CLI::ExistingFile)->capture_default_str();
  multihost_cmd->add_option("--out", multihost.out_dir, "where the table, CSV, plot and logs go")->capture_default_str();

  ClockBenchOptions clock;
  auto* clock_cmd = app.add_subcommand("clock", "error of the client's server-clock estimate");
  clock_cmd->add_option("--seconds", clock.seconds, "how long to sample")->capture_default_str();
  clock_cmd->add_option("--out", clock.out_dir, "where clock.csv goes")->capture_default_str();

  TrackingBenchOptions tracking;
  tracking.config = std::string(AQUAPOOL_SOURCE_DIR) + "/deploy/aqua-room.json";
  auto* tracking_cmd = app.add_subcommand("tracking", "head tracking: motion-to-photon per sync mode, prediction error and cost");
  tracking_cmd->add_option("--config", tracking.config, "cluster config with a 'tracking' section")
      ->check(CLI::ExistingFile)->capture_default_str();
  tracking_cmd->add_option("--modes", tracking.modes, "free, locked, barrier")->capture_default_str();
  tracking_cmd->add_option("--seconds", tracking.seconds, "measured seconds per mode")->check(CLI::Range(2.0, 600.0))
      ->capture_default_str();
  tracking_cmd->add_option("--fps", tracking.fps, "node refresh rate")->check(CLI::Range(1.0, 240.0))->capture_default_str();
  tracking_cmd->add_option("--node-prediction", tracking.node_prediction, "the nodes' --prediction")
      ->check(CLI::IsMember({"none", "velocity", "acceleration"}))->capture_default_str();
  tracking_cmd->add_option("--predictions", tracking.predictions, "predictors scored")->capture_default_str();
  tracking_cmd->add_option("--horizons-ms", tracking.horizons_ms, "prediction horizons swept")->capture_default_str();
  tracking_cmd->add_option("--noise-mm", tracking.noise_mm, "sensor noise of the scored walk")
      ->check(CLI::Range(0.0, 100.0))->capture_default_str();
  tracking_cmd->add_option("--out", tracking.out_dir, "where tables, CSV and plots go")->capture_default_str();
  aquapool::client::add_transport_choice(*tracking_cmd, tracking.transport);

  JournalBenchOptions journal;
  auto* journal_cmd = app.add_subcommand("journal", "commit latency per --fsync policy, restore time per journal size");
  journal_cmd->add_option("--policies", journal.policies, "none, never, everysec, always")
      ->check(CLI::IsMember({"none", "never", "everysec", "always"}))
      ->capture_default_str();
  journal_cmd->add_option("--commits", journal.commits, "measured commits per policy")->check(CLI::Range(1u, 10000000u))
      ->capture_default_str();
  journal_cmd->add_option("--floats", journal.floats, "floats per commit")->check(CLI::Range(1u, 65536u))
      ->capture_default_str();
  journal_cmd->add_option("--restore-commits", journal.restore_commits, "journal sizes to restore, in commits")
      ->capture_default_str();
  journal_cmd->add_option("--work-dir", journal.work_dir, "where the journals go (a real disk, not tmpfs)")
      ->capture_default_str();
  journal_cmd->add_option("--out", journal.out_dir, "where tables, CSV and plots go")->capture_default_str();

  DropletBenchOptions droplet;
  droplet.scene = std::string(AQUAPOOL_SOURCE_DIR) + "/scenes/droplet.json";
  auto* droplet_cmd = app.add_subcommand("droplet", "droplet scene: accuracy knobs against step time, frame rate");
  droplet_cmd->add_option("--scene", droplet.scene, "droplet scene")->check(CLI::ExistingFile)->capture_default_str();
  droplet_cmd->add_option("--paths", droplet.paths, "droplets per path comparison")->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  droplet_cmd->add_option("--path-ticks", droplet.path_ticks, "ticks per compared path")->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  droplet_cmd->add_option("--repeats", droplet.repeats, "timed runs per cell")->check(CLI::Range(1u, 1000u))
      ->capture_default_str();
  droplet_cmd->add_option("--frames", droplet.frames, "frames per frame-rate row")->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  droplet_cmd->add_option("--out", droplet.out_dir, "where tables, CSV and plots go")->capture_default_str();

  SnowBenchOptions snow;
  snow.scene = std::string(AQUAPOOL_SOURCE_DIR) + "/scenes/snow.json";
  auto* snow_cmd = app.add_subcommand("snow", "snow scene: normal error against time, flakes against frame time, frame rate");
  snow_cmd->add_option("--cells", snow.cells, "cell sizes, m")->capture_default_str();
  snow_cmd->add_option("--flakes", snow.flakes, "flake counts")->capture_default_str();
  snow_cmd->add_option("--frames", snow.frames, "timed frames per setting")->check(CLI::Range(1u, 10000u))
      ->capture_default_str();
  snow_cmd->add_option("--warm-tick", snow.warm_tick, "tick the snow has reached when timing starts")
      ->capture_default_str();
  snow_cmd->add_option("--width", snow.width, "frame width")->check(CLI::Range(16u, 4096u))->capture_default_str();
  snow_cmd->add_option("--height", snow.height, "frame height")->check(CLI::Range(16u, 4096u))->capture_default_str();
  snow_cmd->add_option("--scene", snow.scene, "snow scene")->check(CLI::ExistingFile)->capture_default_str();
  snow_cmd->add_option("--out", snow.out_dir, "where tables, CSV and plots go")->capture_default_str();

  IrradianceCommandOptions irradiance;
  auto* irradiance_cmd = app.add_subcommand("irradiance", "compute one irradiance map of a panorama, write it as .hdr");
  irradiance_cmd->add_option("--panorama", irradiance.panorama, "lat-long .exr or .hdr")->required()
      ->check(CLI::ExistingFile);
  irradiance_cmd->add_option("--method", irradiance.method, "brute, downsampled, sh9, monte_carlo")->capture_default_str();
  irradiance_cmd->add_option("--width", irradiance.width, "map width (height = width / 2)")->capture_default_str();
  irradiance_cmd->add_option("--downsample", irradiance.downsample, "downsampled: box factor")->capture_default_str();
  irradiance_cmd->add_option("--samples", irradiance.samples, "monte_carlo: samples per normal")->capture_default_str();
  irradiance_cmd->add_option("--seed", irradiance.seed, "monte_carlo: seed")->capture_default_str();
  irradiance_cmd->add_option("--out", irradiance.out, "the .hdr to write")->required();

  IblBenchOptions ibl;
  ibl.scene = std::string(AQUAPOOL_SOURCE_DIR) + "/scenes/lit-object.json";
  auto* ibl_cmd = app.add_subcommand("ibl", "irradiance methods against brute force; lit-object frame times; subdivision");
  ibl_cmd->add_option("--panoramas", ibl.panoramas, "panoramas (default: Blender's studio-light worlds)");
  ibl_cmd->add_option("--widths", ibl.widths, "irradiance map widths")->capture_default_str();
  ibl_cmd->add_option("--frames", ibl.frames, "measured frames per frame-time row")->check(CLI::Range(1u, 10000u))
      ->capture_default_str();
  ibl_cmd->add_option("--scene", ibl.scene, "lit-object scene (lit-torus.json beside it)")->check(CLI::ExistingFile)
      ->capture_default_str();
  ibl_cmd->add_option("--out", ibl.out_dir, "where tables, CSV and plots go")->capture_default_str();
  ibl_cmd->add_flag("--skip-accuracy", ibl.skip_accuracy, "frame times and subdivision only");
  ibl_cmd->add_flag("--skip-frames", ibl.skip_frames, "irradiance accuracy only");

  FaultBenchOptions faults;
  auto* faults_cmd = app.add_subcommand("faults", "recovery after network faults through aquapool-relay");
  faults_cmd->add_option("--repeats", faults.repeats, "runs per scenario")->check(CLI::Range(1u, 1000u))
      ->capture_default_str();
  faults_cmd->add_option("--subscribers", faults.subscribers, "subscribers behind the relay")
      ->check(CLI::Range(1u, 100u))->capture_default_str();
  faults_cmd->add_option("--rate", faults.write_hz, "writer commits per second")->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  faults_cmd->add_option("--out", faults.out_dir, "where tables, CSV and the plot go")->capture_default_str();
  faults_cmd->add_flag("--netns", faults.netns, "server in network namespace aqp-faults-s (10.204.0.1; needs root)");

  SoakOptions soak;
  auto* soak_cmd = app.add_subcommand("soak", "many subscribers behind a looping fault mix: memory flat, state converges");
  soak_cmd->add_option("--seconds", soak.seconds, "how long the faults run")->check(CLI::Range(1.0, 86400.0))
      ->capture_default_str();
  soak_cmd->add_option("--subscribers", soak.subscribers, "subscribers behind the relay")
      ->check(CLI::Range(1u, 200u))->capture_default_str();
  soak_cmd->add_option("--floats", soak.floats, "floats per commit")->check(CLI::Range(4u, 100000u))
      ->capture_default_str();
  soak_cmd->add_option("--rate", soak.rate_hz, "commits per second")->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  soak_cmd->add_option("--script", soak.script, "fault script instead of the built-in mix")
      ->check(CLI::ExistingFile);
  soak_cmd->add_option("--out", soak.out_dir, "where the table, CSV and plot go")->capture_default_str();

  BadClientBenchOptions bad_clients;
  auto* bad_clients_cmd =
      app.add_subcommand("badclients", "a good client's latency while bad clients hammer the server");
  bad_clients_cmd->add_option("--seconds", bad_clients.seconds, "measured seconds per condition")
      ->check(CLI::Range(0.5, 3600.0))->capture_default_str();
  bad_clients_cmd->add_option("--rate", bad_clients.rate_hz, "good writer's commits per second")
      ->check(CLI::Range(1.0, 1000.0))->capture_default_str();
  bad_clients_cmd->add_option("--out", bad_clients.out_dir, "where the CSV goes")->capture_default_str();

  RejoinOptions rejoin;
  rejoin.scene = std::string(AQUAPOOL_SOURCE_DIR) + "/scenes/fan.json";
  auto* rejoin_cmd = app.add_subcommand("rejoin", "barrier-mode frames lost when a node dies or hangs and returns");
  rejoin_cmd->add_option("--repeats", rejoin.repeats, "runs per kind of loss")->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  rejoin_cmd->add_option("--fps", rejoin.fps, "node refresh rate")->check(CLI::Range(1.0, 240.0))->capture_default_str();
  rejoin_cmd->add_option("--barrier-timeout-ms", rejoin.barrier_timeout_ms, "aquapoold --barrier-timeout")
      ->check(CLI::Range(10u, 10000u))->capture_default_str();
  rejoin_cmd->add_option("--away", rejoin.away_seconds, "seconds between loss and return")
      ->check(CLI::Range(0.1, 60.0))->capture_default_str();
  rejoin_cmd->add_option("--out", rejoin.out_dir, "where the CSV and plot go")->capture_default_str();

  CompareOptions compare;
  bool compare_quick = false;
  auto* compare_cmd = app.add_subcommand("compare", "aquapool over TCP and DDS against Redis pub/sub and ZeroMQ");
  compare_cmd->add_option("--systems", compare.systems, "aquapool-tcp, aquapool-dds, redis, zeromq")
      ->check(CLI::IsMember({"aquapool-tcp", "aquapool-dds", "redis", "zeromq"}))->capture_default_str();
  compare_cmd->add_option("--subscribers", compare.subscribers, "fan-out: subscriber processes")
      ->check(CLI::Range(1u, 60u))->capture_default_str();
  compare_cmd->add_option("--floats", compare.floats, "fan-out: floats per message")
      ->check(CLI::Range(6u, 1000000u))->capture_default_str();
  compare_cmd->add_option("--rate", compare.rate_hz, "fan-out: messages per second")->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  compare_cmd->add_option("--seconds", compare.seconds, "fan-out: measured seconds per row")
      ->check(CLI::Range(0.1, 600.0))->capture_default_str();
  compare_cmd->add_option("--modes", compare.modes, "coherence: free, locked")
      ->check(CLI::IsMember({"free", "locked"}))->capture_default_str();
  compare_cmd->add_option("--displays", compare.displays, "coherence: display processes")
      ->check(CLI::Range(2u, 30u))->capture_default_str();
  compare_cmd->add_option("--samples", compare.samples, "coherence: samples (state level) and grabs (render nodes) at 20 Hz")
      ->check(CLI::Range(1u, 100000u))->capture_default_str();
  compare_cmd->add_option("--latency-budget-ms", compare.latency_budget_ms, "coherence, locked: D")
      ->check(CLI::Range(0.0, 5000.0))->capture_default_str();
  compare_cmd->add_option("--dds-config", compare.dds_config, "aquapool-dds: loopback (default) | lan | a Cyclone DDS XML file");
  compare_cmd->add_flag("--skip-fanout", compare.skip_fanout, "coherence rows only");
  compare_cmd->add_flag("--skip-coherence", compare.skip_coherence, "fan-out rows only");
  compare_cmd->add_flag("--skip-render", compare.skip_render, "coherence at state level only, no render nodes");
  compare_cmd->add_option("--render-nodes", compare.render_nodes, "coherence with render nodes: aquapool-node processes")
      ->check(CLI::Range(2u, 8u))->capture_default_str();
  compare_cmd->add_option("--out", compare.out_dir, "where tables, CSV and plots go")->capture_default_str();
  compare_cmd->add_flag("--quick", compare_quick, "smoke run: 1 and 3 subscribers x 100 floats, 0.5 s, 10 samples");
  DdsSyncOptions ddssync;
  auto* ddssync_cmd = app.add_subcommand("ddssync", "DDS barrier round time (2/4/8 members) and clock_ping, no server");
  ddssync_cmd->add_option("--members", ddssync.members, "member counts")->check(CLI::Range(1u, 32u))->capture_default_str();
  ddssync_cmd->add_option("--frames", ddssync.frames, "measured rounds per member count")->check(CLI::Range(1u, 5000u))
      ->capture_default_str();
  ddssync_cmd->add_option("--pings", ddssync.pings, "clock exchanges")->check(CLI::Range(1u, 100000u))->capture_default_str();
  ddssync_cmd->add_option("--timeouts-ms", ddssync.timeouts_ms, "barrier timeouts to sweep")
      ->check(CLI::Range(1u, 10000u))->capture_default_str();
  ddssync_cmd->add_option("--out", ddssync.out_dir, "where the CSV and plot go")->capture_default_str();
  DdsDepthOptions ddsdepth;
  auto* ddsdepth_cmd = app.add_subcommand("ddsdepth", "DDS history depth: an unpaced writer against a subscriber's re-reads");
  ddsdepth_cmd->add_option("--depths", ddsdepth.depths, "dds_history_depth values")->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  ddsdepth_cmd->add_option("--commits", ddsdepth.commits, "commits per run")->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  ddsdepth_cmd->add_option("--elements", ddsdepth.elements, "elements per commit (4 floats each)")
      ->check(CLI::Range(1u, 4096u))->capture_default_str();
  ddsdepth_cmd->add_option("--subscriber-work-us", ddsdepth.subscriber_work_us, "the subscriber's time per update")
      ->check(CLI::Range(0u, 1000000u))->capture_default_str();
  ddsdepth_cmd->add_option("--repeats", ddsdepth.repeats, "runs per depth")->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  ddsdepth_cmd->add_option("--out", ddsdepth.out_dir, "where the CSV and plot go")->capture_default_str();

  CLI11_PARSE(app, argc, argv);
  try {
    if (*ddssync_cmd) return run_ddssync_bench(ddssync);
    if (*ddsdepth_cmd) return run_dds_depth_bench(ddsdepth);
    if (*tracking_cmd) return run_tracking_bench(tracking);
    if (*fanout_cmd) return run_fanout_bench(fanout);
    if (*cluster_cmd) return run_cluster(cluster);
    if (*multihost_cmd) return run_multihost(multihost);
    if (*clock_cmd) return run_clock_bench(clock);
    if (*journal_cmd) return run_journal_bench(journal);
    if (*droplet_cmd) return run_droplet_bench(droplet);
    if (*snow_cmd) return run_snow_bench(snow);
    if (*irradiance_cmd) return run_irradiance_command(irradiance);
    if (*ibl_cmd) return run_ibl_bench(ibl);
    if (*faults_cmd) return run_fault_bench(faults);
    if (*soak_cmd) return run_soak_bench(soak);
    if (*rejoin_cmd) return run_rejoin_bench(rejoin);
    if (*bad_clients_cmd) return run_bad_client_bench(bad_clients);
    if (*compare_cmd) {
      // The same names as every client's --dds-config (loopback, lan), or a file.
      if (!compare.dds_config.empty()) compare.dds_config = aquapool::client::resolve_dds_config(compare.dds_config);
      return run_compare_bench(compare_quick ? quick_compare_options(compare) : compare);
    }
    if (*coherence_cmd) {
      if (quick) {
        coherence.tests = {"B"};
        coherence.rates = {30};
        coherence.repeats = 1;
      }
      return run_coherence_bench(coherence);
    }
  } catch (const std::exception& e) {
    std::cerr << "aquapool-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
