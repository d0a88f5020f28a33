#pragma once
// A test peer as a child process with pipes to its stdin and stdout: the test reads
// its lines and closes its stdin to make it exit (killed if it does not within 5 s).

#include <chrono>
#include <string>
#include <vector>

#include <sys/types.h>

namespace aquapool::client {

class PeerProcess {
 public:
  PeerProcess(const char* executable, std::vector<std::string> args);
  ~PeerProcess();
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  // The peer's next line, or throws after `timeout`.
  std::string line(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  void say(const std::string& text);
  // Closes stdin (the peer's cue to exit) and waits for it; returns its exit status.
  int finish();
  // SIGKILL: no goodbye, as a crash or a power cut.
  void kill_now();

 private:
  pid_t pid_ = -1;
  int stdin_ = -1;
  int stdout_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::string buffer_;
};

}  // namespace aquapool::client
