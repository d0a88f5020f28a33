#pragma once
// The DDS multi-host run (issue 7): an animator and N render nodes, each in a network
// namespace of its own on one bridge (bench/harness/bridged_hosts.hpp), talking Cyclone DDS
// with deploy/cyclonedds-lan.xml and no aquapoold anywhere. Then, `repeats` times:
// kill one node with SIGKILL, check that the others go on drawing (their frame taps
// advance), restart it and time how long until its tap shows the version that was
// current when it was restarted. A table, multihost.csv, a plot of the frames every
// node presented over time, and the children's logs go to out_dir.

#include <cstdint>
#include <filesystem>
#include <string>

#include "bench/harness/command.hpp"

namespace aquapool::bench::dds {

struct MultihostOptions {
  std::uint32_t nodes = 3;
  std::string sync = "free";  // free | locked | barrier (where the DDS transport has a barrier)
  std::uint32_t repeats = 3;  // kill-and-restart cycles, the victim taking turns
  double away_seconds = 2;    // between the kill and the restart
  double fps = 30;
  double update_hz = 30;
  double rejoin_limit_seconds = 30;  // a restarted node slower than this fails the run
  std::uint32_t dds_domain = 0;      // the namespaces' network is private, so 0 is safe
  std::filesystem::path scene;
  std::filesystem::path out_dir = "out/multihost";
};

// What run_multihost returns when this process may not create namespaces (no root, no
// `ip`): ctest's SKIP_RETURN_CODE.
inline constexpr int kMultihostSkipped = 77;

// 0 when every node came up, the survivors advanced through every kill and every
// restarted node showed the current version in time; 1 otherwise (saying what failed);
// kMultihostSkipped when namespaces cannot be made here. Namespaces are removed on
// every exit path, SIGINT and SIGTERM included.
int run_multihost(const MultihostOptions& options);

// `aquapool-bench multihost`: adds the subcommand and its options to `app`.
harness::Command add_multihost_command(CLI::App& app);

}  // namespace aquapool::bench::dds
