// aquapool-bench: the measurements behind aquapool's claims. Each subcommand starts
// what it needs (aquapoold, writers, nodes) on loopback, runs for a bounded time,
// prints a table and writes CSV (and plots) under --out.

#include <iostream>

#include <CLI/CLI.hpp>

#include "bench/bad_client_bench.hpp"
#include "bench/child_process.hpp"
#include "bench/clock_bench.hpp"
#include "bench/cluster_run.hpp"
#include "bench/coherence_bench.hpp"
#include "bench/fault_bench.hpp"
#include "bench/fanout_bench.hpp"
#include "bench/rejoin_bench.hpp"
#include "bench/soak_bench.hpp"

int main(int argc, char** argv) {
  using namespace aquapool::bench;
  reap_children_on_signal();
  CLI::App app{"aquapool-bench: fan-out latency and frame-coherence benchmarks"};
  app.require_subcommand(1);

  FanoutOptions fanout;
  auto* fanout_cmd = app.add_subcommand("fanout", "commit-to-callback latency for 1..30 subscribers");
  fanout_cmd->add_option("--subscribers", fanout.subscribers, "subscriber counts")->capture_default_str();
  fanout_cmd->add_option("--floats", fanout.floats, "floats per commit")->capture_default_str();
  fanout_cmd->add_option("--rate", fanout.rate_hz, "commits per second")->capture_default_str();
  fanout_cmd->add_option("--seconds", fanout.seconds, "measured seconds per configuration")->capture_default_str();
  fanout_cmd->add_option("--out", fanout.out_dir, "where the CSV goes")->capture_default_str();

  CoherenceOptions coherence;
  coherence.scene = std::string(AQUAPOOL_SOURCE_DIR) + "/scenes/fan.json";
  bool quick = false;
  auto* coherence_cmd = app.add_subcommand("coherence", "the AQUA paper's Tests A, B, C in every sync mode");
  coherence_cmd->add_option("--tests", coherence.tests, "A (remote server), B (same host), C (object count)")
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
  coherence_cmd->add_flag("--quick", quick, "Test B at 30 Hz only, every mode: the README's main job");

  ClusterOptions cluster;
  cluster.config = std::string(AQUAPOOL_SOURCE_DIR) + "/deploy/aqua-room.json";
  auto* cluster_cmd = app.add_subcommand("cluster", "start aquapoold, the animator and one node per display of a cluster config");
  cluster_cmd->add_option("--config", cluster.config, "cluster config")->check(CLI::ExistingFile)->capture_default_str();
  cluster_cmd->add_option("--seconds", cluster.seconds, "how long the nodes run")->capture_default_str();
  cluster_cmd->add_option("--fps", cluster.fps, "node refresh rate")->capture_default_str();
  cluster_cmd->add_option("--out", cluster.out_dir, "frames, logs and one PNG per display")->capture_default_str();

  ClockBenchOptions clock;
  auto* clock_cmd = app.add_subcommand("clock", "error of the client's server-clock estimate");
  clock_cmd->add_option("--seconds", clock.seconds, "how long to sample")->capture_default_str();
  clock_cmd->add_option("--out", clock.out_dir, "where clock.csv goes")->capture_default_str();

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

  CLI11_PARSE(app, argc, argv);
  try {
    if (*fanout_cmd) return run_fanout_bench(fanout);
    if (*cluster_cmd) return run_cluster(cluster);
    if (*clock_cmd) return run_clock_bench(clock);
    if (*faults_cmd) return run_fault_bench(faults);
    if (*soak_cmd) return run_soak_bench(soak);
    if (*rejoin_cmd) return run_rejoin_bench(rejoin);
    if (*bad_clients_cmd) return run_bad_client_bench(bad_clients);
    if (*coherence_cmd) {
      if (quick) {
        coherence.tests = {"B"};
        coherence.rates = {30};
      }
      return run_coherence_bench(coherence);
    }
  } catch (const std::exception& e) {
    std::cerr << "aquapool-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
