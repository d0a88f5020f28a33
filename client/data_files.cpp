#include "client/data_files.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace aquapool::client {

namespace {
// bin/ (installed, build tree) and tests/<folder>/ (test binaries) lie at most two
// levels below the tree's root.
constexpr int kLevelsUp = 3;
constexpr const char* kDataSubdir = "share/aquapool";
}  // namespace

std::filesystem::path data_dir() {
  if (const char* overridden = std::getenv("AQUAPOOL_DATA_DIR"); overridden != nullptr && *overridden != '\0') {
    if (!std::filesystem::is_directory(overridden)) {
      throw std::runtime_error(std::string("AQUAPOOL_DATA_DIR=") + overridden + " is not a directory");
    }
    return overridden;
  }
  std::error_code error;
  const auto binary = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find this binary's path (/proc/self/exe): " + error.message());
  std::filesystem::path tree = binary.parent_path();
  for (int level = 0; level < kLevelsUp && !tree.empty(); ++level, tree = tree.parent_path()) {
    if (std::filesystem::is_directory(tree / kDataSubdir)) return tree / kDataSubdir;
    if (tree == tree.root_path()) break;
  }
  throw std::runtime_error("no " + std::string(kDataSubdir) + "/ in the " + std::to_string(kLevelsUp) +
                           " directories above " + binary.string() +
                           " (install aquapool, build it, or set AQUAPOOL_DATA_DIR)");
}

std::filesystem::path data_file(std::string_view relative) {
  const auto path = data_dir() / relative;
  if (!std::filesystem::exists(path)) throw std::runtime_error(path.string() + ": no such aquapool data file");
  return path;
}

}  // namespace aquapool::client
