#pragma once
// PNG plots through gnuplot (Debian's gnuplot-nox): the bench writes a data file and
// a script beside the PNG, so anyone can restyle a plot without rerunning the bench.

#include <string>
#include <vector>

namespace aquapool::bench {

struct Series {
  std::string title;
  std::vector<double> x, y;
};

struct PlotSpec {
  std::string title, x_label, y_label;
  std::string path;  // the PNG; the .dat and .gp go beside it
  bool log_x = false, log_y = false;
};

// Returns false (and says why on stderr) when gnuplot is missing or fails; the data
// and script are written either way.
bool plot_lines(const PlotSpec& spec, const std::vector<Series>& series);

}  // namespace aquapool::bench
