#pragma once
// Tells from a pixel-difference count how many animation steps apart two frames are,
// as the AQUA paper reads its sorted difference tables: "every interval indicates the
// delay of exactly one frame". The intervals come from calibration renders of the
// same scene k steps apart, so the classifier knows what one, two, three steps look
// like for this scene, size and update rate.

#include <cstddef>
#include <vector>

namespace aquapool::bench::coherence {

class PixelClassifier {
 public:
  // step_counts[k-1]: the typical differing-pixel count of frames k steps apart.
  explicit PixelClassifier(std::vector<double> step_counts);

  // 0 for identical frames, else the k whose calibrated count is nearest.
  std::size_t steps(std::size_t differing_pixels) const;
  const std::vector<double>& step_counts() const { return step_counts_; }

 private:
  std::vector<double> step_counts_;
};

}  // namespace aquapool::bench::coherence
