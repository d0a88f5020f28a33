// aquapoold as systemd's Type=notify service would see it, without systemd: the test
// is the notify socket ($NOTIFY_SOCKET, a Unix datagram socket it binds) and reads
// READY=1 once the server listens, WATCHDOG=1 while it runs, STOPPING=1 at SIGTERM.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>

#include "tests/support/process.hpp"
#include "tests/support/server_process.hpp"

namespace aquapool {
namespace {

using namespace std::chrono_literals;

class NotifySocket {
 public:
  NotifySocket() : path_(std::filesystem::temp_directory_path() / ("aquapool-notify-" + std::to_string(getpid()))) {
    std::filesystem::remove(path_);
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, path_.c_str(), sizeof(address.sun_path) - 1);
    if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
      throw std::runtime_error("cannot bind the notify socket " + path_.string());
    }
  }
  ~NotifySocket() {
    ::close(fd_);
    std::filesystem::remove(path_);
  }
  const std::filesystem::path& path() const { return path_; }

  // The next datagram within `bound`, or nullopt.
  std::optional<std::string> next(std::chrono::milliseconds bound) {
    pollfd wait{fd_, POLLIN, 0};
    if (::poll(&wait, 1, static_cast<int>(bound.count())) <= 0) return std::nullopt;
    char buffer[4096];
    const auto n = ::recv(fd_, buffer, sizeof(buffer), 0);
    if (n <= 0) return std::nullopt;
    return std::string(buffer, static_cast<std::size_t>(n));
  }

  // Reads datagrams until one contains `line`, at most `count` of them, each within `bound`.
  bool saw(const std::string& line, int count = 50, std::chrono::milliseconds bound = 10s) {
    for (int i = 0; i < count; ++i) {
      const auto message = next(bound);
      if (!message) return false;
      if (message->find(line) != std::string::npos) return true;
    }
    return false;
  }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

TEST(ServiceNotifyIntegrationTest, SaysReadyPingsTheWatchdogAndSaysStopping) {
  NotifySocket notify;
  test::Process server({.argv = {"/usr/bin/env", "NOTIFY_SOCKET=" + notify.path().string(), "WATCHDOG_USEC=200000",
                                 test::ServerProcess::binary(), "--port", "0"}});
  const auto ready = notify.next(10s);
  ASSERT_TRUE(ready) << server.output();
  EXPECT_NE(ready->find("READY=1"), std::string::npos) << *ready;
  EXPECT_NE(ready->find("STATUS=listening on 127.0.0.1:"), std::string::npos) << *ready;
  // Every 100 ms: three pings, not timed, only counted.
  EXPECT_TRUE(notify.saw("WATCHDOG=1"));
  EXPECT_TRUE(notify.saw("WATCHDOG=1"));
  EXPECT_TRUE(notify.saw("WATCHDOG=1"));
  server.signal(SIGTERM);
  EXPECT_TRUE(notify.saw("STOPPING=1")) << server.output();
  EXPECT_EQ(server.wait(10s), 0) << server.output();
}

TEST(ServiceNotifyIntegrationTest, WithoutAWatchdogItOnlySaysReady) {
  NotifySocket notify;
  test::Process server({.argv = {"/usr/bin/env", "NOTIFY_SOCKET=" + notify.path().string(),
                                 test::ServerProcess::binary(), "--port", "0"}});
  const auto ready = notify.next(10s);
  ASSERT_TRUE(ready) << server.output();
  EXPECT_NE(ready->find("READY=1"), std::string::npos) << *ready;
  server.signal(SIGTERM);
  const auto next = notify.next(10s);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->find("WATCHDOG=1"), std::string::npos) << *next;
  EXPECT_NE(next->find("STOPPING=1"), std::string::npos) << *next;
  EXPECT_EQ(server.wait(10s), 0) << server.output();
}

}  // namespace
}  // namespace aquapool
