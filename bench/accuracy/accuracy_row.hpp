#pragma once
// One row of the accuracy report: one setting of one accuracy knob of one scene, what
// it costs in time and how far it is from the knob's reference. The columns of
// accuracy.csv, in this order.

#include <string>

namespace aquapool::bench::accuracy {

struct AccuracyRow {
  std::string scene;       // "lit-object", "snow", "droplet", "curvilinear"
  std::string knob;        // "irradiance method", "normal method x cell size", ...
  std::string setting;     // "sh9_lights-w64-l1024", "paired 0.25 m", ...
  double time_ms = 0;      // what the setting costs, median (see the knob's reference)
  double error = 0;        // how far from the reference, in error_unit; +inf: unbounded ("all")
  std::string error_unit;  // "% mean relative", "deg mean angular", ...
  std::string reference;   // what the error is measured against, and what time counts
  bool is_default = false; // the shipped scene's setting
};

}  // namespace aquapool::bench::accuracy
