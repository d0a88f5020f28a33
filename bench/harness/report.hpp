#pragma once
// The step every bench ends a measurement with, in one place so that every bench's
// output reads the same way: each result table printed under a heading that says what
// was measured and how busy this shared host was (load_average.hpp), the same table
// as CSV, the plots drawn from it, all in the bench's --out folder, and at the end one
// line naming every file written there.
//
// Not thread-safe: a bench reports from its main thread.

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bench/harness/plot.hpp"
#include "bench/harness/table.hpp"

namespace aquapool::bench::harness {

// Its arguments streamed into one string, as std::cout prints them, so a heading
// built from numbers reads as the bench's other lines do (60, 0.5; not 60.000000).
template <typename... Parts>
std::string text(const Parts&... parts) {
  std::ostringstream s;
  (s << ... << parts);
  return s.str();
}

class Report {

 public:
  // Creates `out_dir` and its parents where they are missing; prints to `out`.
  Report(std::filesystem::path out_dir, std::ostream& out);

  const std::filesystem::path& out_dir() const { return out_dir_; }

  // Prints "\n<heading>; 1-minute load L:" and the table, and writes the table as
  // out_dir/csv_name. Throws std::runtime_error when the CSV cannot be written.
  void table(const std::string& heading, const Table& table, const std::string& csv_name);
  // Writes the table as out_dir/csv_name without printing it: the rows behind a
  // printed summary, too many for a terminal.
  void csv(const Table& table, const std::string& csv_name);
  // Draws out_dir/png_name, its .dat and .gp beside it (plot.hpp); a missing gnuplot
  // is said on stderr and leaves the data and the script.
  void plot(const std::string& png_name, const PlotSpec& spec, const std::vector<Series>& series);

  // Prints "\nwrote <files> in <out_dir>", the files in the order they were written.
  void print_written() const;

 private:
  std::filesystem::path out_dir_;
  std::ostream& out_;
  std::vector<std::string> written_;
};

}  // namespace aquapool::bench::harness
