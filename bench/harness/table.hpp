#pragma once
// A result table printed aligned on the terminal and written as CSV, from one source
// so the two can never disagree.

#include <iosfwd>
#include <string>
#include <vector>

namespace aquapool::bench::harness {

class Table {
 public:
  explicit Table(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  void add_row(std::vector<std::string> cells);
  void print(std::ostream& out) const;
  void write_csv(const std::string& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

std::string fixed(double value, int decimals);

}  // namespace aquapool::bench::harness
