#pragma once
// CPU time this process has used, its threads' (llvmpipe's rasterizer) included: what
// a frame costs on a shared machine, where its wall time is what it got.

namespace aquapool::bench::harness {

// CLOCK_PROCESS_CPUTIME_ID in milliseconds.
double process_cpu_ms();

}  // namespace aquapool::bench::harness
