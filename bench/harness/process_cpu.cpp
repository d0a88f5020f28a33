#include "bench/harness/process_cpu.hpp"

#include <ctime>

namespace aquapool::bench::harness {

double process_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

}  // namespace aquapool::bench::harness
