#pragma once
// One coherence measurement, the AQUA paper's experiment: aquapoold and the animator
// (on this host or on a "remote host" namespace; over DDS the animator alone), N render nodes with identical
// viewing conditions, and a grabber that captures every node once in each slot of
// its rate at a random instant (grab_instants.hpp), superimposes the frames and
// counts the pixels that differ.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/harness/stats.hpp"
#include "client/transport_cli.hpp"
#include "node/sync_mode.hpp"

namespace aquapool::bench::coherence {

struct RunSpec {
  node::SyncMode mode = node::SyncMode::Free;
  double update_hz = 30;
  std::uint32_t objects = 1;
  bool remote_server = false;  // Test A: server and animator in another namespace
  std::uint32_t nodes = 2;
  std::uint32_t grabs = 200;
  double grab_hz = 20;
  std::uint32_t width = 800, height = 600;
  double fps = 60;
  int latency_budget_ms = 50;
  int barrier_present_lead_ms = 5;  // aquapoold's: a swap release is presented this long after it
  std::uint64_t seed = 1;           // the grab instants'
  std::uint32_t extra_draw_ms = 0;  // added to the last node's draws: a slower member
  // The nodes' --clock: auto takes this host's one clock as it is; estimate makes each
  // node estimate it from pings, as nodes on other hosts must.
  std::string clock = "auto";
  // window: the nodes present in X11 windows side by side on $DISPLAY; grab_screen
  // reads that screen at each instant too, as the paper's frame grabber did.
  bool windows = false;
  bool grab_screen = false;
  std::filesystem::path scene;
  std::optional<std::uint32_t> grid_count;  // for a fan_grid scene: = objects
  std::filesystem::path work_dir;  // logs of the children
  // tcp: aquapoold carries the pools; dds: no server, animator and nodes share a DDS domain.
  client::TransportFlags transport;
};

struct RunResult {
  std::uint32_t grabs = 0;
  std::uint32_t out_of_sync = 0;              // grabs where some node differs from node 0
  std::vector<std::uint32_t> steps_by_pixels; // [k]: grabs k steps apart, by pixel counts
  std::vector<std::uint32_t> steps_by_version;// [k]: grabs k versions apart, from the taps
  std::uint32_t classifier_agrees = 0;        // grabs where both ways give the same k
  std::vector<std::size_t> pixel_differences; // per grab, sorted descending (the paper's tables)
  harness::Summary commit_to_present_ms;               // of every grabbed frame
  double min_node_fps = 0;                    // the slowest node's presented frame rate
  std::uint32_t missing = 0;                  // grabs where a node's tap had no frame for the instant
  double grid_hz = 0;                         // locked: the grid the grabbed frames lay on (0: not locked)
  double budget_ms = 0;                       // locked: the median D the grabbed frames drew with
  double model_expected = 0;                  // free: out-of-sync grabs the δ/P model predicts from the phases
  // Synced modes: per grab where every node shows the same frame, how far apart the
  // nodes presented it (µs). The clock estimates' disagreement, plus any lateness: a
  // grab that falls inside that spread sees the displays differ.
  harness::Summary present_spread_us;
  // grab_screen: grabs whose screen capture had the windows differ, and grabs where the
  // screen and the taps said the same (both in step, or both not).
  std::uint32_t screen_grabs = 0;
  std::uint32_t screen_out_of_sync = 0;
  std::uint32_t screen_agrees_with_taps = 0;
};

// Runs one measurement; throws std::runtime_error when a child fails to start, and
// std::invalid_argument for a remote server over DDS (there is no server).
RunResult run_coherence(const RunSpec& spec);

}  // namespace aquapool::bench::coherence
