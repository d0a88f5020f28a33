#pragma once
// PNG plots through gnuplot (Debian's gnuplot-nox): the bench writes a data file and
// a script beside the PNG, so anyone can restyle a plot without rerunning the bench.

#include <filesystem>
#include <string>
#include <vector>

namespace aquapool::bench::harness {

struct Series {
  std::string title;
  std::vector<double> x, y;
  std::vector<double> y_min{}, y_max{};  // when given (one per point): the spread of repeats, drawn as bars
};

struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  bool bars = false;  // boxes at each x instead of lines (a category per x)
  std::vector<std::pair<double, std::string>> x_tics{};  // named positions on x (categories)
};

// Draws `png`, with the data (.dat) and the script (.gp) beside it. Returns false (and
// says why on stderr) when gnuplot is missing or fails; the data and script are
// written either way.
bool plot_lines(const PlotSpec& spec, const std::filesystem::path& png, const std::vector<Series>& series);

}  // namespace aquapool::bench::harness
