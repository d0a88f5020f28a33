#include "bench/harness/console_process.hpp"

#include <stdexcept>

namespace aquapool::bench::harness {

RunningConsole start_console(const ConsoleSpec& spec) {
  const auto port_file = spec.out_dir / "console.port";
  const auto log = spec.out_dir / "console.log";
  std::filesystem::create_directories(spec.out_dir);
  std::filesystem::remove(port_file);
  std::vector<std::string> args = {"--config", std::filesystem::absolute(spec.config).string(), "--port",
                                   std::to_string(spec.port), "--run-id", spec.run_id, "--port-file", port_file.string()};
  if (!spec.server.empty()) args.insert(args.end(), {"--server", spec.server});
  ChildProcess process({.program = executable_dir() + "/aquapool-console", .args = args, .env = {}, .netns = {},
                        .log_file = log.string()});
  try {
    const auto port = wait_for_port_file(port_file.string(), std::chrono::seconds(10));
    return {std::move(process), port};
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("aquapool-console did not come up (" + std::string(e.what()) + "); see " + log.string());
  }
}

}  // namespace aquapool::bench::harness
