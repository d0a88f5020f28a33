#pragma once
// CPU time this process has used, its threads' (llvmpipe's rasterizer) included: what
// a frame costs on a shared machine, where its wall time is what it got.

#include <cstdint>
#include <optional>

namespace aquapool::bench::harness {

// CLOCK_PROCESS_CPUTIME_ID in milliseconds.
double process_cpu_ms();

// CPU time process `pid` (another one: a server under test) has used so far, in
// nanoseconds: the sum over its threads' /proc/PID/task/*/schedstat, which the kernel
// keeps in ns (its /proc/PID/stat counts 10 ms ticks, too coarse for one bench row).
// Threads that ended are not counted. Nothing when the process is gone.
std::optional<std::int64_t> process_cpu_ns(int pid);

}  // namespace aquapool::bench::harness
