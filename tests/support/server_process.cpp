#include "tests/support/server_process.hpp"

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace aquapool::test {
namespace {

using namespace std::chrono_literals;

std::filesystem::path make_temp_directory() {
  std::string pattern = (std::filesystem::temp_directory_path() / "aquapoold-test-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  return pattern;
}

void write_file(const std::filesystem::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::trunc);
  out << content;
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// fork + exec with stdout and stderr appended to `log`; the child dies with us.
pid_t spawn(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot open " + log.string());
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log_fd);
    throw std::runtime_error("fork failed");
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(log_fd);
  return pid;
}

// Waits up to `timeout` for the child to end; false while it still runs.
bool wait_for_exit(pid_t pid, std::chrono::milliseconds timeout, int& status) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return true;
    if (r < 0) throw std::runtime_error("waitpid failed");
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
}

}  // namespace

std::string ServerProcess::binary() { return AQUAPOOLD_PATH; }

ServerProcess::ServerProcess(ServerProcessOptions options) : options_(std::move(options)) {
  directory_ = make_temp_directory();
  if (!options_.config_json.empty()) write_file(directory_ / "config.json", options_.config_json);
  if (!options_.token.empty()) write_file(directory_ / "token", options_.token + "\n");
  try {
    start();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove_all(directory_, ec);
    throw;
  }
}

ServerProcess::~ServerProcess() {
  stop();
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
  pid_ = spawn(args, directory_ / "aquapoold.log");

  const auto deadline = std::chrono::steady_clock::now() + 10s;  // a hang guard only
  while (true) {
    std::ifstream in(port_file);
    unsigned port = 0;
    if (in >> port && port > 0 && port < 65536) {
      port_ = static_cast<std::uint16_t>(port);
      return;
    }
    int status = 0;
    if (wait_for_exit(pid_, 0ms, status)) {
      pid_ = -1;
      throw std::runtime_error("aquapoold exited with status " + std::to_string(exit_code_of(status)) +
                               " before listening:\n" + log());
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      stop();
      throw std::runtime_error("aquapoold did not write its port file within 10 s:\n" + log());
    }
    std::this_thread::sleep_for(10ms);
  }
}

bool ServerProcess::running() {
  if (pid_ < 0) return false;
  int status = 0;
  if (wait_for_exit(pid_, 0ms, status)) {
    status_ = exit_code_of(status);
    pid_ = -1;
    return false;
  }
  return true;
}

void ServerProcess::restart() {
  stop();
  start();
}

int ServerProcess::stop(std::chrono::milliseconds grace) {
  if (pid_ < 0) return status_;
  ::kill(pid_, SIGCONT);  // in case a test stopped it
  ::kill(pid_, SIGTERM);
  int status = 0;
  if (!wait_for_exit(pid_, grace, status)) {
    ::kill(pid_, SIGKILL);
    wait_for_exit(pid_, 10s, status);
  }
  status_ = exit_code_of(status);
  pid_ = -1;
  return status_;
}

void ServerProcess::signal(int signal_number) const {
  if (pid_ > 0) ::kill(pid_, signal_number);
}

std::string ServerProcess::log() const { return read_file(directory_ / "aquapoold.log"); }

RunResult run_aquapoold(const std::vector<std::string>& args, std::chrono::milliseconds timeout) {
  const auto directory = make_temp_directory();
  const auto log = directory / "output";
  std::vector<std::string> full{ServerProcess::binary()};
  full.insert(full.end(), args.begin(), args.end());
  const pid_t pid = spawn(full, log);
  int status = 0;
  if (!wait_for_exit(pid, timeout, status)) {
    ::kill(pid, SIGKILL);
    wait_for_exit(pid, 10s, status);
  }
  RunResult result{exit_code_of(status), read_file(log)};
  std::error_code ec;
  std::filesystem::remove_all(directory, ec);
  return result;
}

}  // namespace aquapool::test
