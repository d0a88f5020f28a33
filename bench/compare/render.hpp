#pragma once
// The compare bench's Test B with real render nodes: aquapool-node drawing the fan
// scene with OSMesa, grabbed and diffed by the coherence bench's own run
// (bench/coherence/run.hpp), once over TCP (through aquapoold) and once over DDS (no server).
// Redis and ZeroMQ have no render node, so they appear only in the state-level rows.

#include "bench/compare/compare_bench.hpp"
#include "bench/harness/report.hpp"

namespace aquapool::bench::compare {

// Runs free and locked (options.modes) for aquapool-tcp and aquapool-dds where they are
// in options.systems; reports the table as compare_render_coherence.csv. Returns
// false when a row failed (its note says why).
bool run_render_coherence(const CompareOptions& options, harness::Report& report);


}  // namespace aquapool::bench::compare
