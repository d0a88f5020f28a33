#pragma once
// Several "hosts" on this machine joined like machines on one LAN switch: a network
// namespace per host, each with one veth "eth0" whose other end is a port of a bridge
// that lives in a namespace of its own (so this host's network is never touched).
// Multicast flows across the bridge, as on a LAN, so Cyclone DDS discovers peers with
// deploy/cyclonedds-lan.xml unchanged. Needs root (CAP_NET_ADMIN); everything is torn
// down when this goes away, and leftovers of a killed run under the same prefix are
// removed first.

#include <string>
#include <vector>

namespace aquapool::bench::harness {

class BridgedHosts {
 public:
  // Namespaces "<prefix>-br" (the bridge) and "<prefix>-<host>" for each host, with
  // addresses <subnet_prefix>.<10 + i>/24 (subnet_prefix like "10.207.0"). Throws
  // std::runtime_error naming the failed `ip` command.
  BridgedHosts(const std::string& prefix, const std::string& subnet_prefix, const std::vector<std::string>& hosts);
  ~BridgedHosts();
  BridgedHosts(const BridgedHosts&) = delete;
  BridgedHosts& operator=(const BridgedHosts&) = delete;

  // The namespace of host i, for ChildSpec::netns.
  const std::string& netns(std::size_t host) const { return namespaces_.at(host); }
  const std::string& address(std::size_t host) const { return addresses_.at(host); }

 private:
  std::string bridge_namespace_;
  std::vector<std::string> namespaces_;
  std::vector<std::string> addresses_;
  void tear_down();
};

}  // namespace aquapool::bench::harness
