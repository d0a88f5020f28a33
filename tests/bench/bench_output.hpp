#pragma once
// What a real aquapool-bench run wrote, for the integration tests that check it: the
// rows of a CSV, each as column name → cell (a missing cell is empty). A run is
// started with test::run (tests/support/process.hpp) within kBenchRunBound.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace aquapool::bench::test {

// Under the ctest TIMEOUT of these tests (240 s), so that a run that hangs is killed
// and its output shown rather than the whole test cut off.
inline constexpr std::chrono::seconds kBenchRunBound{230};

inline std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path) {
  auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream s(text);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    return cells;
  };
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = i < cells.size() ? cells[i] : "";
    rows.push_back(row);
  }
  return rows;
}

}  // namespace aquapool::bench::test
