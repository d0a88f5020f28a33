#pragma once
// A "remote host" on this machine, for the paper's Test A: a network namespace joined
// to this one by a veth pair, each end with an address of a /30 that exists only
// between the two. Needs root (CAP_NET_ADMIN); torn down when this goes away. Names
// are fixed per use, so a run killed before its clean-up leaves nothing that the next
// run does not remove first (two benches of the same kind cannot run at once).

#include <string>

namespace aquapool::bench::harness {

class RemoteHost {
 public:
  // `name` is at most 10 characters (it also names the veth ends). Throws
  // std::runtime_error naming the failed `ip` command.
  explicit RemoteHost(const std::string& name);
  // The same on another /30: `remote_address` inside, `local_address` on this side.
  RemoteHost(const std::string& name, std::string remote_address, std::string local_address);
  ~RemoteHost();
  RemoteHost(const RemoteHost&) = delete;
  RemoteHost& operator=(const RemoteHost&) = delete;

  const std::string& netns() const { return name_; }
  const std::string& remote_address() const { return remote_address_; }  // inside the namespace
  const std::string& local_address() const { return local_address_; }    // this side of the veth

  // Whether this process may create namespaces (root); says why not in `reason`.
  static bool available(std::string& reason);

 private:
  std::string name_;
  std::string local_veth_;
  std::string remote_address_;
  std::string local_address_;
};

}  // namespace aquapool::bench::harness
