#include "protocol/clock_domain.hpp"

#include <algorithm>
#include <fstream>
#include <string>

#include <sys/stat.h>

namespace aquapool::protocol {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

ClockDomain read_this_clock_domain() {
  std::string boot_id;
  std::ifstream("/proc/sys/kernel/random/boot_id") >> boot_id;
  struct stat time_namespace {};
  // Kernels before 5.6 have no time namespaces, so all their processes share one.
  const std::uint64_t inode = ::stat("/proc/self/ns/time", &time_namespace) == 0 ? time_namespace.st_ino : 0;
  return clock_domain_from(boot_id.c_str(), inode);
}

}  // namespace

ClockDomain clock_domain_from(const char* boot_id, std::uint64_t time_namespace) {
  ClockDomain domain{};
  std::size_t nibbles = 0;
  for (const char* c = boot_id; *c != '\0'; ++c) {
    if (*c == '-') continue;
    const int digit = hex_digit(*c);
    if (digit < 0 || nibbles == 2 * domain.size()) return {};
    domain[nibbles / 2] = static_cast<std::uint8_t>(domain[nibbles / 2] | (digit << (nibbles % 2 == 0 ? 4 : 0)));
    ++nibbles;
  }
  if (nibbles != 2 * domain.size()) return {};
  for (std::size_t i = 0; i < 8; ++i) {
    domain[8 + i] = static_cast<std::uint8_t>(domain[8 + i] ^ ((time_namespace >> (8 * i)) & 0xff));
  }
  return domain;
}

const ClockDomain& this_clock_domain() {
  static const ClockDomain domain = read_this_clock_domain();
  return domain;
}

bool same_clock(const ClockDomain& a, const ClockDomain& b) {
  const bool unknown = std::all_of(a.begin(), a.end(), [](std::uint8_t byte) { return byte == 0; });
  return !unknown && a == b;
}

}  // namespace aquapool::protocol
