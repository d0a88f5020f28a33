#include "bench/coherence/pixel_classifier.hpp"

#include <cmath>
#include <stdexcept>

namespace aquapool::bench::coherence {

PixelClassifier::PixelClassifier(std::vector<double> step_counts) : step_counts_(std::move(step_counts)) {
  if (step_counts_.empty()) throw std::invalid_argument("pixel classifier needs at least one calibrated step");
  for (double c : step_counts_) {
    if (!(c > 0)) throw std::invalid_argument("a calibrated step must change some pixels");
  }
}

std::size_t PixelClassifier::steps(std::size_t differing_pixels) const {
  if (differing_pixels == 0) return 0;
  const double d = static_cast<double>(differing_pixels);
  std::size_t best = 0;
  for (std::size_t k = 1; k < step_counts_.size(); ++k) {
    if (std::abs(d - step_counts_[k]) < std::abs(d - step_counts_[best])) best = k;
  }
  return best + 1;
}

}  // namespace aquapool::bench::coherence
