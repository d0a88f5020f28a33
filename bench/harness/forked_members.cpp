#include "bench/harness/forked_members.hpp"

#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace aquapool::bench::harness {
namespace {

struct Member {
  pid_t pid = -1;
  int output = -1;
};

void write_all(int fd, const std::vector<double>& values) {
  const auto* bytes = reinterpret_cast<const char*>(values.data());
  std::size_t left = values.size() * sizeof(double);
  while (left > 0) {
    const auto wrote = ::write(fd, bytes, left);
    if (wrote <= 0) return;
    bytes += wrote;
    left -= static_cast<std::size_t>(wrote);
  }
}

}  // namespace

std::vector<std::vector<double>> run_forked_members(std::uint32_t count, const MemberJob& job,
                                                    std::chrono::seconds limit, const std::string& what) {
  // A child that logs would otherwise flush what this process had buffered, again.
  std::cout.flush();
  std::fflush(nullptr);
  std::vector<Member> children;
  for (std::uint32_t i = 0; i < count; ++i) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      ::close(fds[0]);
      int status = 0;
      try {
        write_all(fds[1], job(i));
      } catch (const std::exception& error) {
        std::cerr << what << " " << i << ": " << error.what() << "\n";
        status = 1;
      }
      ::close(fds[1]);
      _exit(status);  // not exit(): the parent's static state is not this process's to tear down
    }
    ::close(fds[1]);
    children.push_back({pid, fds[0]});
  }
  std::vector<std::vector<double>> results;
  const auto deadline = std::chrono::steady_clock::now() + limit;
  bool failed = false;
  for (auto& child : children) {
    std::string bytes;
    char chunk[65536];
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      pollfd input{child.output, POLLIN, 0};
      if (left.count() <= 0 || poll(&input, 1, static_cast<int>(left.count())) <= 0) {
        failed = true;
        break;
      }
      const auto got = read(child.output, chunk, sizeof chunk);
      if (got <= 0) break;
      bytes.append(chunk, static_cast<std::size_t>(got));
    }
    ::close(child.output);
    if (failed) kill(child.pid, SIGKILL);
    int status = 0;
    waitpid(child.pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) failed = true;
    std::vector<double> values(bytes.size() / sizeof(double));
    std::memcpy(values.data(), bytes.data(), values.size() * sizeof(double));
    results.push_back(std::move(values));
  }
  if (failed) {
    throw std::runtime_error("a " + what + " process failed or ran past " + std::to_string(limit.count()) + " s");
  }
  return results;
}

}  // namespace aquapool::bench::harness
