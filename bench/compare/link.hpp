#pragma once
// What `aquapool-bench compare` needs from each compared system (docs/COMPARE.md):
// a publishing side in the bench process — the system's server, if it has one, and
// its writer — and a receiving side in each subscriber or display process. The four
// systems: "aquapool-tcp" (aquapoold + Client), "aquapool-dds" (Client over Cyclone
// DDS, no server), "redis" (redis-server pub/sub + hiredis), "zeromq" (PUB/SUB).
// Systems whose library was not found at build time exist by name and say so.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace aquapool::bench::compare {

// The compared systems, in table order.
const std::vector<std::string>& compare_systems();

// Why `system` cannot run in this build or on this host (library not built,
// redis-server missing), or nullopt when it can. Throws std::invalid_argument for a
// name that is none of compare_systems().
std::optional<std::string> system_unavailable(const std::string& system);

// The bench's side: owns the system's server process (stopped and reaped with this
// object) and its writer. Not thread-safe; one thread publishes.
class PublishingSide {
 public:
  virtual ~PublishingSide() = default;
  // What a receiver passes to connect_receiver to reach this system.
  virtual std::string address() const = 0;
  // Sends one payload to every receiver; blocks at most as long as the system's own
  // send does (aquapool over TCP and Redis wait for their server's reply).
  virtual void publish(std::span<const std::byte> payload) = 0;
  // The system's server process, whose CPU time per message the bench reports
  // (aquapoold, redis-server); nothing for a system without one.
  virtual std::optional<int> server_pid() const { return std::nullopt; }
};

struct LinkOptions {
  std::string system;
  std::uint32_t payload_bytes = 0;
  std::string work_dir;  // for server logs and files
  std::chrono::milliseconds timeout{5000};  // connecting, starting a server
  std::string dds_config;  // aquapool-dds: Cyclone DDS XML instead of deploy/cyclonedds-loopback.xml
};

// Starts `options.system`'s server (if any) on an ephemeral loopback port and its
// writer. Throws std::runtime_error naming the system and what failed.
std::unique_ptr<PublishingSide> start_publishing_side(const LinkOptions& options);

// Called with each payload a receiver takes, on the receiver's thread (the one in
// poll()) or, for aquapool, the client's event thread; one call at a time.
using PayloadHandler = std::function<void(std::span<const std::byte> payload)>;

class ReceivingSide {
 public:
  virtual ~ReceivingSide() = default;
  // Takes what arrives within `timeout` and hands it to the handler. A system that
  // delivers on its own thread (aquapool's Client) just waits here.
  virtual void poll(std::chrono::milliseconds timeout) = 0;
  // True when the handler runs on a thread of the system's own (aquapool's Client):
  // a caller that only waits for the end then needs no poll() loop, whose timeouts
  // would wake it every slice with nothing to take.
  virtual bool delivers_on_its_own_thread() const { return false; }
};

// Connects to the system at `address` and subscribes. Throws std::runtime_error
// naming the system and the address when that fails within options.timeout.
std::unique_ptr<ReceivingSide> connect_receiver(const LinkOptions& options, const std::string& address,
                                                PayloadHandler handler);

}  // namespace aquapool::bench::compare
