#pragma once
// The lit-object scene's irradiance knobs against brute force on Blender's eight
// studio-light panoramas: method × map width × down-sample × Monte Carlo samples ×
// lights, and the error budget the default scene states. Each setting's error is the
// worst over the panoramas of its mean relative error (a budget must hold on every
// panorama); its time is the median over them of one computation.

#include <cstdint>
#include <vector>

#include "bench/accuracy/accuracy_row.hpp"

namespace aquapool::bench::accuracy {

struct IrradianceKnobOptions {
  std::vector<std::uint32_t> widths{64};
  bool monte_carlo = false;  // the rows of Monte Carlo at 64, 256 and 1024 samples
  double default_budget = 0.01;  // what scenes/lit-object.json states
  std::uint32_t default_width = 64;
};

// Throws PanoramaError when a Blender panorama is missing (Debian's blender-data).
std::vector<AccuracyRow> irradiance_rows(const IrradianceKnobOptions& options);

}  // namespace aquapool::bench::accuracy
