#include "bench/harness/bridged_hosts.hpp"

#include <cstdlib>
#include <stdexcept>

namespace aquapool::bench::harness {
namespace {

void ip(const std::string& args) {
  const std::string command = "ip " + args + " >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("bridged namespaces: ip " + args + " failed");
}

void delete_namespace(const std::string& name) {
  // Deleting a namespace deletes the veth ends and the bridge inside it.
  std::system(("ip netns del " + name + " >/dev/null 2>&1").c_str());
}

}  // namespace

BridgedHosts::BridgedHosts(const std::string& prefix, const std::string& subnet_prefix,
                           const std::vector<std::string>& hosts)
    : bridge_namespace_(prefix + "-br") {
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    namespaces_.push_back(prefix + "-" + hosts[i]);
    addresses_.push_back(subnet_prefix + "." + std::to_string(10 + i));
  }
  tear_down();  // leftovers of a run that was killed before its clean-up
  try {
    ip("netns add " + bridge_namespace_);
    ip("-n " + bridge_namespace_ + " link add br0 type bridge");
    // Without an IGMP querier a snooping bridge may stop forwarding DDS discovery.
    ip("-n " + bridge_namespace_ + " link set br0 type bridge mcast_snooping 0");
    ip("-n " + bridge_namespace_ + " link set br0 up");
    for (std::size_t i = 0; i < hosts.size(); ++i) {
      const std::string& ns = namespaces_[i];
      const std::string port = "p" + std::to_string(i);
      ip("netns add " + ns);
      ip("-n " + ns + " link add eth0 type veth peer name " + port + " netns " + bridge_namespace_);
      ip("-n " + bridge_namespace_ + " link set " + port + " master br0 up");
      ip("-n " + ns + " addr add " + addresses_[i] + "/24 dev eth0");
      ip("-n " + ns + " link set eth0 up");
      ip("-n " + ns + " link set lo up");
    }
  } catch (...) {
    tear_down();
    throw;
  }
}

BridgedHosts::~BridgedHosts() { tear_down(); }

void BridgedHosts::tear_down() {
  for (const auto& ns : namespaces_) delete_namespace(ns);
  delete_namespace(bridge_namespace_);
}

}  // namespace aquapool::bench::harness
