#include "bench/harness/source_tree.hpp"

namespace aquapool::bench::harness {

std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(AQUAPOOL_SOURCE_DIR) / relative;
}

}  // namespace aquapool::bench::harness
