#include "bench/harness/remote_host.hpp"

#include <cstdlib>
#include <stdexcept>

#include <unistd.h>

namespace aquapool::bench::harness {
namespace {

void ip(const std::string& args) {
  const std::string command = "ip " + args + " 2>/dev/null";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("network namespace set-up failed: ip " + args);
}

}  // namespace

bool RemoteHost::available(std::string& reason) {
  if (geteuid() != 0) {
    reason = "needs root to create a network namespace (ip netns add)";
    return false;
  }
  if (std::system("command -v ip >/dev/null 2>&1") != 0) {
    reason = "the ip command (iproute2) is not installed";
    return false;
  }
  return true;
}

RemoteHost::RemoteHost(const std::string& name) : RemoteHost(name, "10.203.0.1", "10.203.0.2") {}

RemoteHost::RemoteHost(const std::string& name, std::string remote_address, std::string local_address)
    : name_(name),
      local_veth_(name.substr(0, 10) + "-h"),
      remote_address_(std::move(remote_address)),
      local_address_(std::move(local_address)) {
  const std::string remote_veth = name.substr(0, 10) + "-r";
  // Leftovers of a killed run.
  std::system(("ip link del " + local_veth_ + " 2>/dev/null").c_str());
  std::system(("ip netns del " + name_ + " 2>/dev/null").c_str());
  ip("netns add " + name_);
  try {
    ip("link add " + local_veth_ + " type veth peer name " + remote_veth);
    ip("link set " + remote_veth + " netns " + name_);
    ip("addr add " + local_address_ + "/30 dev " + local_veth_);
    ip("link set " + local_veth_ + " up");
    ip("-n " + name_ + " addr add " + remote_address_ + "/30 dev " + remote_veth);
    ip("-n " + name_ + " link set " + remote_veth + " up");
    ip("-n " + name_ + " link set lo up");
  } catch (...) {
    std::system(("ip link del " + local_veth_ + " 2>/dev/null").c_str());
    std::system(("ip netns del " + name_ + " 2>/dev/null").c_str());
    throw;
  }
}

RemoteHost::~RemoteHost() {
  std::system(("ip link del " + local_veth_ + " 2>/dev/null").c_str());
  std::system(("ip netns del " + name_ + " 2>/dev/null").c_str());
}

}  // namespace aquapool::bench::harness
