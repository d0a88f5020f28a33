#pragma once
// One subcommand of aquapool-bench. Each bench adds its own, with its options, from
// its own file (add_<name>_command), so bench/main.cpp is only the list of them; main
// parses the command line and runs the one that was chosen.

#include <functional>

namespace CLI {
class App;
}

namespace aquapool::bench::harness {

struct Command {
  CLI::App* app = nullptr;   // the subcommand, owned by aquapool-bench's CLI::App
  std::function<int()> run;  // runs the bench with the parsed options; returns the exit status
};

}  // namespace aquapool::bench::harness
