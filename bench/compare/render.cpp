#include "bench/compare/render.hpp"

#include <algorithm>
#include <iostream>

#include "bench/coherence/run.hpp"
#include "bench/harness/load_average.hpp"
#include "bench/harness/report.hpp"
#include "client/data_files.hpp"

namespace aquapool::bench::compare {

using harness::Report;
using harness::Table;
using harness::fixed;
using harness::load_average;
using harness::text;

namespace {

// 201–229 are the fan-out rows' domains (compare_aquapool_link.cpp); one above them.
constexpr std::uint32_t kRenderDdsDomain = 230;

client::TransportFlags transport_for(const std::string& system, const CompareOptions& options) {
  client::TransportFlags flags;
  if (system == "aquapool-dds") {
    flags.transport = "dds";
    flags.dds_domain = kRenderDdsDomain;
    flags.dds_config = options.dds_config;
  }
  return flags;
}

}  // namespace

bool run_render_coherence(const CompareOptions& options, Report& report) {
  Table table({"system", "mode", "nodes", "rate_hz", "grabs", "out_of_sync", "missing", "commit_to_present_p50_ms",
               "min_node_fps", "load_1m", "note"});
  bool failed = false;
  for (const auto& mode_name : options.modes) {
    for (const std::string system : {"aquapool-tcp", "aquapool-dds"}) {
      if (std::find(options.systems.begin(), options.systems.end(), system) == options.systems.end()) continue;
      std::cerr << "compare render coherence: " << system << ", " << mode_name << "\n";
      coherence::RunSpec spec;
      spec.mode = *node::sync_mode_from_name(mode_name);
      spec.update_hz = options.coherence_rate_hz;
      spec.nodes = options.render_nodes;
      spec.grabs = options.samples;
      spec.fps = options.display_fps;
      spec.latency_budget_ms = static_cast<int>(options.latency_budget_ms);
      spec.scene = client::data_file("scenes/fan.json");
      spec.work_dir = options.out_dir / "work" / ("render-" + system + "-" + mode_name);
      spec.transport = transport_for(system, options);
      const auto load = load_average();
      try {
        const auto r = coherence::run_coherence(spec);
        table.add_row({system, mode_name, std::to_string(spec.nodes), fixed(spec.update_hz, 0), std::to_string(r.grabs),
                       std::to_string(r.out_of_sync), std::to_string(r.missing), fixed(r.commit_to_present_ms.p50, 1),
                       fixed(r.min_node_fps, 1), load, ""});
      } catch (const std::exception& e) {
        table.add_row({system, mode_name, std::to_string(spec.nodes), fixed(spec.update_hz, 0), "-", "-", "-", "-", "-",
                       load, std::string("failed: ") + e.what()});
        failed = true;
      }
    }
  }
  const coherence::RunSpec defaults;
  report.table(text("coherence, Test B with render nodes (aquapool-node, OSMesa, fan scene, ", defaults.width, "x",
                    defaults.height, "), grabbed at ", fixed(defaults.grab_hz, 0), " Hz; locked D = ",
                    fixed(options.latency_budget_ms, 0), " ms"),
               table, "compare_render_coherence.csv");

  return !failed;
}

}  // namespace aquapool::bench::compare
