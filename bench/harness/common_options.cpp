#include "bench/harness/common_options.hpp"

#include <CLI/CLI.hpp>

namespace aquapool::bench::harness {

CLI::Option* add_out_option(CLI::App& command, std::filesystem::path& out_dir, const std::string& help) {
  return command.add_option("--out", out_dir, help)->capture_default_str();
}

CLI::Option* add_seconds_option(CLI::App& command, double& seconds, const std::string& help) {
  // A run of no time measures nothing, and the rows' rates divide by it.
  return command.add_option("--seconds", seconds, help)->capture_default_str()->check(CLI::Range(0.1, 86400.0));
}

}  // namespace aquapool::bench::harness
