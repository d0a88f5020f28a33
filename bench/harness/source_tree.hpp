#pragma once
// Where the benches' default inputs are: the project has no install step and its
// binaries run from the build tree, so a default scene or cluster config is a file of
// the source tree this build came from.

#include <filesystem>
#include <string>

namespace aquapool::bench::harness {

// `relative` (e.g. "scenes/fan.json") under the source tree's root.
std::filesystem::path source_path(const std::string& relative);

}  // namespace aquapool::bench::harness
