#include "bench/harness/process_cpu.hpp"

#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace aquapool::bench::harness {

double process_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

std::optional<std::int64_t> process_cpu_ns(int pid) {
  const std::filesystem::path tasks = "/proc/" + std::to_string(pid) + "/task";
  std::error_code ec;
  std::filesystem::directory_iterator it(tasks, ec);
  if (ec) return std::nullopt;
  std::int64_t total = 0;
  for (const auto& task : it) {
    // The first of schedstat's three fields: time on a CPU, ns.
    std::ifstream in(task.path() / "schedstat");
    std::int64_t on_cpu = 0;
    if (in >> on_cpu) total += on_cpu;
  }
  return total;
}

}  // namespace aquapool::bench::harness
