#include "tests/dds/peer_process.hpp"

#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace aquapool::client {

PeerProcess::PeerProcess(const char* executable, std::vector<std::string> args) {
  int to_child[2];
  int from_child[2];
  // Close-on-exec, so that a peer started later does not hold this one's stdin open.
  if (pipe2(to_child, O_CLOEXEC) != 0 || pipe2(from_child, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    dup2(to_child[0], STDIN_FILENO);
    dup2(from_child[1], STDOUT_FILENO);
    for (const int fd : {to_child[0], to_child[1], from_child[0], from_child[1]}) ::close(fd);
    std::vector<char*> argv{const_cast<char*>(executable)};
    for (auto& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    execv(executable, argv.data());
    _exit(127);
  }
  ::close(to_child[0]);
  ::close(from_child[1]);
  stdin_ = to_child[1];
  stdout_ = from_child[0];
}

PeerProcess::~PeerProcess() {
  finish();
  ::close(stdout_);
}

int PeerProcess::finish() {
  if (stdin_ >= 0) ::close(stdin_);
  stdin_ = -1;
  if (reaped_) return status_;
  for (int i = 0; i < 100 && waitpid(pid_, &status_, WNOHANG) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (waitpid(pid_, &status_, WNOHANG) == 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &status_, 0);
  }
  reaped_ = true;
  return status_;
}

void PeerProcess::kill_now() {
  if (reaped_) return;
  kill(pid_, SIGKILL);
  waitpid(pid_, &status_, 0);
  reaped_ = true;
}

std::string PeerProcess::line(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (const auto end = buffer_.find('\n'); end != std::string::npos) {
      auto result = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      return result;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd input{stdout_, POLLIN, 0};
    if (left.count() <= 0 || poll(&input, 1, static_cast<int>(left.count())) <= 0) {
      throw std::runtime_error("the DDS peer said nothing within the timeout");
    }
    char chunk[4096];
    const auto got = read(stdout_, chunk, sizeof chunk);
    if (got <= 0) throw std::runtime_error("the DDS peer exited");
    buffer_.append(chunk, static_cast<std::size_t>(got));
  }
}

void PeerProcess::say(const std::string& text) {
  const auto message = text + "\n";
  if (::write(stdin_, message.data(), message.size()) != static_cast<ssize_t>(message.size())) {
    throw std::runtime_error("could not write to the DDS peer");
  }
}

}  // namespace aquapool::client
