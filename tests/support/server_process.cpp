#include "tests/support/server_process.hpp"

#include <fstream>
#include <stdexcept>

namespace aquapool::test {
namespace {

using namespace std::chrono_literals;

void write_file(const std::filesystem::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::trunc);
  out << content;
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

std::string ServerProcess::binary() { return AQUAPOOLD_PATH; }

ServerProcess::ServerProcess(ServerProcessOptions options) : options_(std::move(options)) {
  directory_ = make_temp_directory("aquapoold-test");
  if (!options_.config_json.empty()) write_file(directory_ / "config.json", options_.config_json);
  if (!options_.token.empty()) write_file(directory_ / "token", options_.token + "\n");
  try {
    start();
  } catch (...) {
    process_.reset();
    std::error_code ec;
    std::filesystem::remove_all(directory_, ec);
    throw;
  }
}

ServerProcess::~ServerProcess() {
  stop();
  process_.reset();
  std::error_code ec;
  std::filesystem::remove_all(directory_, ec);
}

void ServerProcess::start() {
  const auto port_file = directory_ / "port";
  std::filesystem::remove(port_file);
  std::vector<std::string> args{binary(), "--listen", "127.0.0.1", "--port", std::to_string(port_),
                                "--port-file", port_file.string()};
  if (!options_.config_json.empty()) args.insert(args.end(), {"--config", (directory_ / "config.json").string()});
  if (!options_.token.empty()) args.insert(args.end(), {"--token-file", (directory_ / "token").string()});
  args.insert(args.end(), options_.extra_args.begin(), options_.extra_args.end());
  process_.reset();  // the log is appended to, so a restarted server's follows the last one's
  process_.emplace(ProcessOptions{.argv = args, .output = directory_ / "aquapoold.log"});
  unsigned port = 0;
  process_->wait_until("aquapoold to write its port file", [&] {
    std::ifstream in(port_file);
    return in >> port && port > 0 && port < 65536;
  }, {.time = 10s, .interval = 10ms});
  port_ = static_cast<std::uint16_t>(port);
}

void ServerProcess::restart() {
  stop();
  start();
}

int ServerProcess::stop(std::chrono::milliseconds grace) { return process_->stop(grace); }

std::string ServerProcess::log() const { return read_text(directory_ / "aquapoold.log"); }

RunResult run_aquapoold(const std::vector<std::string>& args, std::chrono::milliseconds timeout) {
  std::vector<std::string> argv{ServerProcess::binary()};
  argv.insert(argv.end(), args.begin(), args.end());
  return run(std::move(argv), timeout);
}

}  // namespace aquapool::test
