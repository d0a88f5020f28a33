#include "bench/harness/plot.hpp"

#include <cstdlib>
#include <fstream>
#include <iostream>

namespace aquapool::bench::harness {
namespace {

// A gnuplot single-quoted string: only a quote itself needs escaping, by doubling.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool plot_lines(const PlotSpec& spec, const std::filesystem::path& png, const std::vector<Series>& series) {
  const std::string data = std::filesystem::path(png).replace_extension(".dat").string();
  const std::string script = std::filesystem::path(png).replace_extension(".gp").string();
  {
    std::ofstream out(data);
    for (const auto& s : series) {
      out << "# " << s.title << "\n";
      const bool spread = s.y_min.size() == s.x.size() && s.y_max.size() == s.x.size();
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        out << s.x[i] << " " << s.y[i];
        if (spread) out << " " << s.y_min[i] << " " << s.y_max[i];
        out << "\n";
      }
      out << "\n\n";  // gnuplot: a new data block per series
    }
  }
  {
    std::ofstream out(script);
    out << "set terminal pngcairo size 900,560 noenhanced font 'Sans,11'\n"
        << "set output " << quoted(png.string()) << "\n"
        << "set title " << quoted(spec.title) << "\n"
        << "set xlabel " << quoted(spec.x_label) << "\nset ylabel " << quoted(spec.y_label) << "\n"
        << "set grid\nset key outside right top\n";
    if (spec.log_x) out << "set logscale x\n";
    if (spec.log_y) out << "set logscale y\n";
    if (spec.bars) out << "set style fill solid 0.6 border -1\nset boxwidth 0.6\nset yrange [0:*]\nset offsets 0.5, 0.5, 0, 0\n";
    if (!spec.x_tics.empty()) {
      out << "set xtics (";
      for (std::size_t i = 0; i < spec.x_tics.size(); ++i) {
        out << (i ? ", " : "") << quoted(spec.x_tics[i].second) << " " << spec.x_tics[i].first;
      }
      out << ")\n";
    }
    out << "plot ";
    for (std::size_t i = 0; i < series.size(); ++i) {
      const bool spread = !series[i].y_min.empty();
      const char* style = spec.bars ? (spread ? "boxerrorbars" : "boxes")
                                    : (spread ? "yerrorlines lw 2 pt 7" : "linespoints lw 2 pt 7");
      out << (i ? ", " : "") << quoted(data) << " index " << i << (spread && spec.bars ? " using 1:2:3:4:(0.3)" : "")
          << " with " << style << " title " << quoted(series[i].title);
    }
    out << "\n";
  }
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    std::cerr << "plot: gnuplot is not installed; wrote " << script << " and " << data << "\n";
    return false;
  }
  if (std::system(("gnuplot '" + script + "'").c_str()) != 0) {
    std::cerr << "plot: gnuplot failed on " << script << "\n";
    return false;
  }
  return true;
}

}  // namespace aquapool::bench::harness
