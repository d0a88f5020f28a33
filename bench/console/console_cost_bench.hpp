#pragma once
// `aquapool-bench console-cost`: what aquapool-console costs the render nodes, and how
// old a frame is when its thumbnail reaches a browser. The room of a cluster config
// runs twice as long as --seconds: first alone, then with aquapool-console beside it
// and one headless Chromium page pulling its 10 Hz thumbnails of every display.
//
// Node figures come from the nodes' own status (node/node_status.hpp), once a second
// each: the frame time p95 of that second and its fps, and the presents missed in the
// phase. Glass to page is measured in the page (console/page.hpp): from a frame's
// present stamp, carried in its thumbnail message, to the message's arrival.

#include <filesystem>

#include "bench/harness/command.hpp"

namespace aquapool::bench::console {

struct ConsoleCostOptions {
  std::filesystem::path config;
  std::filesystem::path out_dir = "out/console-cost";
  double seconds = 20;   // each phase
  double warmup = 3;     // before each phase: nodes settle, the page fills
  double fps = 60;
  double update_hz = 30;
  std::string window = "1280x900";  // the page's size, so the thumbnails' width
};

int run_console_cost(const ConsoleCostOptions& options);

harness::Command add_console_cost_command(CLI::App& app);

}  // namespace aquapool::bench::console
