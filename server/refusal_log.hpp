#pragma once
// What the server logs about connections it refuses at --max-connections. A flood of
// connections must not become a flood of log lines (a disk filled, the one I/O thread
// busy formatting): the first refusal says why at once; later ones are counted and
// said in one line a second at most.
//
// No clock, no logging of its own: time comes in as a value and the line to log, if
// any, goes back out (server/listener.cpp logs it).

#include <cstdint>
#include <optional>
#include <string>

namespace aquapool::server {

class RefusalLog {
 public:
  static constexpr std::int64_t kIntervalNs = 1'000'000'000;

  // A connection was refused at `now_ns` because `why`; the line to log now, if any.
  std::optional<std::string> refused(std::int64_t now_ns, const std::string& why);

 private:
  std::optional<std::int64_t> last_line_ns_;
  std::uint64_t unsaid_ = 0;  // refusals since the last line
};

}  // namespace aquapool::server
