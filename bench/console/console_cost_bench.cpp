#include "bench/console/console_cost_bench.hpp"

#include <unistd.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>

#include "bench/harness/common_options.hpp"
#include "bench/harness/console_process.hpp"
#include "bench/harness/headless_browser.hpp"
#include "bench/harness/report.hpp"
#include "bench/harness/room.hpp"
#include "bench/harness/stats.hpp"
#include "client/data_files.hpp"
#include "client/server_address.hpp"
#include "console/node_status_feed.hpp"
#include "node/frame_tap.hpp"

namespace aquapool::bench::console {
namespace {

using harness::fixed;
using harness::HeadlessBrowser;
using Clock = std::chrono::steady_clock;

std::chrono::milliseconds ms_of(double seconds) { return std::chrono::milliseconds(static_cast<long long>(seconds * 1000)); }

struct Phase {
  std::vector<double> frame_time_p95_ms, fps;  // one per node per status (a second)
  std::uint64_t missed_presents = 0;
};

// The nodes' statuses for `seconds`: each new one (a node writes one a second) once.
Phase measure(const aquapool::console::NodeStatusFeed& feed, std::size_t nodes, double seconds) {
  Phase phase;
  std::vector<std::int64_t> last_written(nodes, 0);
  std::vector<std::uint64_t> missed_at_start(nodes, 0);
  for (std::uint32_t i = 0; i < nodes; ++i) {
    const auto s = feed.status(i);
    last_written[i] = s ? s->written_at_ns : 0;
    missed_at_start[i] = s ? s->missed_presents : 0;
  }
  for (const auto end = Clock::now() + ms_of(seconds); Clock::now() < end;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    for (std::uint32_t i = 0; i < nodes; ++i) {
      const auto s = feed.status(i);
      if (!s || s->written_at_ns == last_written[i]) continue;
      last_written[i] = s->written_at_ns;
      phase.frame_time_p95_ms.push_back(static_cast<double>(s->frame_time_p95_ns) / 1e6);
      phase.fps.push_back(s->fps);
    }
  }
  for (std::uint32_t i = 0; i < nodes; ++i) {
    const auto s = feed.status(i);
    if (s) phase.missed_presents += s->missed_presents - missed_at_start[i];
  }
  return phase;
}

// Every display tile's thumbnail count on the page.
double thumbnails_on(HeadlessBrowser& page) {
  return page.evaluate("Array.from(document.querySelectorAll('.display')).reduce((n, e) => n + Number(e.dataset.images), 0)")
      .get<double>();
}

}  // namespace

int run_console_cost(const ConsoleCostOptions& o) {
  if (!HeadlessBrowser::installed()) {
    throw std::runtime_error(std::string(HeadlessBrowser::kMissing) + ": glass to page is measured in the browser");
  }
  harness::Room room({.config = o.config, .out_dir = o.out_dir, .update_hz = o.update_hz, .transport = {}});
  const std::string run_id = "console-cost-" + std::to_string(getpid());
  const auto& names = room.displays();
  std::vector<harness::ChildProcess> nodes;
  for (std::size_t i = 0; i < names.size(); ++i) {
    nodes.emplace_back(room.node_spec(i, {"--fps", std::to_string(o.fps), "--tap", node::tap_name(run_id, names[i])}));
  }
  auto status_options = client::options_for_server(room.address(), "");
  status_options.client_name = "console-cost-bench";
  const aquapool::console::NodeStatusFeed feed(status_options);
  std::cout << names.size() << " nodes at " << o.fps << " fps on " << room.address() << "; " << o.seconds
            << " s without the console, then " << o.seconds << " s with it and one page\n";
  std::this_thread::sleep_for(ms_of(o.warmup));
  const Phase alone = measure(feed, names.size(), o.seconds);

  auto console = harness::start_console(
      {.config = o.config, .port = 0, .run_id = run_id, .server = room.address(), .out_dir = o.out_dir});
  HeadlessBrowser page(console.url(), o.window, o.out_dir);
  std::this_thread::sleep_for(ms_of(o.warmup));
  // The page keeps its latency samples in `latencies` (console/page.hpp): from here on.
  page.evaluate("latencies.length = 0");
  const double thumbnails_before = thumbnails_on(page);
  const Phase watched = measure(feed, names.size(), o.seconds);
  const double thumbnails = thumbnails_on(page) - thumbnails_before;
  const auto glass = page.evaluate("latencies.slice()");
  std::vector<double> glass_ms;
  for (const auto& l : glass) glass_ms.push_back(l.get<double>());
  page.screenshot(o.out_dir / "console-page.png");

  harness::Table table({"console", "nodes", "statuses", "node_fps_p50", "frame_time_p95_p50_ms", "frame_time_p95_max_ms",
                        "missed_presents", "thumbnails_per_s", "glass_to_page_p50_ms", "glass_to_page_p99_ms",
                        "glass_samples"});
  const auto row = [&](const char* console_column, const Phase& p, std::optional<double> per_s,
                       const std::vector<double>& glass_samples) {
    const auto frame = harness::summarize(p.frame_time_p95_ms), fps = harness::summarize(p.fps);
    const auto g = harness::summarize(glass_samples);
    table.add_row({console_column, std::to_string(names.size()), std::to_string(frame.count), fixed(fps.p50, 1),
                   fixed(frame.p50, 2), fixed(frame.max, 2), std::to_string(p.missed_presents),
                   per_s ? fixed(*per_s, 1) : "-", g.count ? fixed(g.p50, 1) : "-", g.count ? fixed(g.p99, 1) : "-",
                   std::to_string(g.count)});
  };
  row("none", alone, std::nullopt, {});
  row("1 page", watched, thumbnails / o.seconds, glass_ms);
  harness::Report report(o.out_dir, std::cout);
  report.table(harness::text("console cost: ", names.size(), " nodes at ", o.fps, " fps, ", o.seconds,
                             " s a phase, without and with aquapool-console and a ", o.window, " page"),
               table, "console-cost.csv");
  report.print_written();
  return 0;
}

harness::Command add_console_cost_command(CLI::App& app) {
  const auto options = std::make_shared<ConsoleCostOptions>();
  options->config = client::data_file("deploy/aqua-room.json");
  auto* command = app.add_subcommand("console-cost", "node frame time without and with aquapool-console and a page; glass to page");
  command->add_option("--config", options->config, "cluster config")->check(CLI::ExistingFile)->capture_default_str();
  harness::add_seconds_option(*command, options->seconds, "each phase's length");
  command->add_option("--warmup", options->warmup, "seconds before each phase")->capture_default_str();
  command->add_option("--fps", options->fps, "node refresh rate")->capture_default_str();
  command->add_option("--window", options->window, "the page's WIDTHxHEIGHT")->capture_default_str();
  harness::add_out_option(*command, options->out_dir, "console-cost.csv, the page's screenshot, logs");
  return {command, [options] { return run_console_cost(*options); }};
}

}  // namespace aquapool::bench::console
