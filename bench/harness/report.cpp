#include "bench/harness/report.hpp"

#include <ostream>

#include "bench/harness/load_average.hpp"

namespace aquapool::bench::harness {

Report::Report(std::filesystem::path out_dir, std::ostream& out) : out_dir_(std::move(out_dir)), out_(out) {
  std::filesystem::create_directories(out_dir_);
}

void Report::table(const std::string& heading, const Table& table, const std::string& csv_name) {
  out_ << "\n" << heading << "; 1-minute load " << load_average() << ":\n";
  table.print(out_);
  csv(table, csv_name);
}

void Report::csv(const Table& table, const std::string& csv_name) {
  table.write_csv((out_dir_ / csv_name).string());
  written_.push_back(csv_name);
}

void Report::plot(const std::string& png_name, const PlotSpec& spec, const std::vector<Series>& series) {
  plot_lines(spec, out_dir_ / png_name, series);
  written_.push_back(png_name);
}

void Report::print_written() const {
  if (written_.empty()) return;
  out_ << "\nwrote ";
  for (std::size_t i = 0; i < written_.size(); ++i) out_ << (i ? ", " : "") << written_[i];
  out_ << " in " << out_dir_.string() << "\n";
}

}  // namespace aquapool::bench::harness
