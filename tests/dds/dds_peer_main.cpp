// A second process for the DDS transport tests: allocates a data pool over DDS and
// writes commits in which every float of every element equals the commit's number,
// so a reader can tell a whole commit from half of one. It talks over stdin/stdout:
// prints "allocated", waits for a "go" line (unless --go-now), writes, prints
// "wrote N", then keeps its writers (and so the pool's durable state) alive until
// stdin closes or --hold-ms passes. --token and --name set the credentials it
// announces (a wrong token makes it the unauthorised writer of the rights test);
// --dds-config another Cyclone XML (the DDS Security test's).
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include <poll.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "client/client.hpp"
#include "pools/elements.hpp"

int main(int argc, char** argv) {
  CLI::App app("DDS test writer");
  std::string pool;
  std::uint32_t domain = 0;
  std::uint32_t elements = 8;
  std::uint32_t floats_per_element = 16;
  std::uint64_t commits = 10;
  bool go_now = false;
  std::string token;
  std::string name = "dds-test-writer";
  std::string dds_config;
  int hold_ms = 30000;
  app.add_option("--pool", pool, "pool name")->required();
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 230));
  app.add_option("--elements", elements, "elements in the pool")->check(CLI::Range(1, 4096));
  app.add_option("--floats", floats_per_element, "floats per element")->check(CLI::Range(1, 1024));
  app.add_option("--commits", commits, "commits to write")->check(CLI::Range(0, 100000));
  app.add_flag("--go-now", go_now, "write without waiting for a go line");
  app.add_option("--token", token, "the shared token (none: empty)");
  app.add_option("--name", name, "client name its writers announce");
  app.add_option("--dds-config", dds_config, "Cyclone DDS XML (none: the loopback one)");
  app.add_option("--hold-ms", hold_ms, "how long to keep the pool alive after writing")->check(CLI::Range(0, 120000));
  CLI11_PARSE(app, argc, argv);
  // stdout is the conversation with the test.
  spdlog::set_default_logger(spdlog::stderr_color_mt("dds-peer"));

  try {
    aquapool::client::ClientOptions options;
    options.transport = "dds";
    options.dds_domain = domain;
    options.role = "writer";
    options.token = token;
    options.client_name = name;
    options.dds_config = dds_config;
    aquapool::client::Client client(options);
    const auto handle =
        client.allocate(pool, aquapool::protocol::PoolKind::Data, elements, floats_per_element * 4);
    std::cout << "allocated" << std::endl;
    if (!go_now) {
      std::string line;
      if (!std::getline(std::cin, line) || line != "go") return 2;
    }
    std::vector<float> values(std::size_t{elements} * floats_per_element);
    for (std::uint64_t commit = 1; commit <= commits; ++commit) {
      values.assign(values.size(), static_cast<float>(commit));
      client.write(handle, {{0, elements, aquapool::pools::encode_floats(values)}});
    }
    std::cout << "wrote " << commits << std::endl;
    // Held until the test closes our stdin (or the hold time runs out).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(hold_ms);
    while (std::chrono::steady_clock::now() < deadline) {
      pollfd input{STDIN_FILENO, POLLIN, 0};
      if (poll(&input, 1, 100) > 0) {
        char byte = 0;
        if (read(STDIN_FILENO, &byte, 1) <= 0) break;
      }
    }
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "dds peer: " << error.what() << std::endl;
    return 1;
  }
}
