#pragma once
// Order statistics for latency samples. Medians and tail percentiles, never means
// alone: this machine is shared and noisy.

#include <cstdint>
#include <vector>

namespace aquapool::bench::harness {

struct Summary {
  std::size_t count = 0;
  double p50 = 0, p99 = 0, max = 0, min = 0;
};

// Nearest-rank percentiles of `samples` (any unit); an empty input gives zeros.
Summary summarize(std::vector<double> samples);
double percentile_sorted(const std::vector<double>& sorted, double p);

}  // namespace aquapool::bench::harness
