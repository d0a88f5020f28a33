#pragma once
// The options many benches share, added the same way in each: --out, the folder the
// bench writes its tables, CSV, plots and logs to (a path), and --seconds, how long it
// measures. Each bench gives its own default (the variable's value, shown in --help)
// and its own help text, which says what the folder holds or what the seconds are
// per. --transport and its DDS flags are client::add_transport_choice
// (client/transport_cli.hpp), the same function every client binary uses.

#include <filesystem>
#include <string>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace aquapool::bench::harness {

CLI::Option* add_out_option(CLI::App& command, std::filesystem::path& out_dir, const std::string& help);
CLI::Option* add_seconds_option(CLI::App& command, double& seconds, const std::string& help);

}  // namespace aquapool::bench::harness
