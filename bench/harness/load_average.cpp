#include "bench/harness/load_average.hpp"

#include <fstream>

namespace aquapool::bench::harness {

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  in >> one;
  return one.empty() ? "?" : one;
}

}  // namespace aquapool::bench::harness
