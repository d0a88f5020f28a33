#include "server/refusal_log.hpp"

#include <fmt/format.h>

namespace aquapool::server {

std::optional<std::string> RefusalLog::refused(std::int64_t now_ns, const std::string& why) {
  unsaid_ += 1;
  if (last_line_ns_ && now_ns - *last_line_ns_ < kIntervalNs) return std::nullopt;
  std::string line = unsaid_ == 1 ? "refused a connection: " + why
                                  : fmt::format("refused {} connections in the last {:.1f} s: {}", unsaid_,
                                                static_cast<double>(now_ns - *last_line_ns_) / 1e9, why);
  last_line_ns_ = now_ns;
  unsaid_ = 0;
  return line;
}

}  // namespace aquapool::server
