#pragma once
// Transport over Cyclone DDS (docs/DDS.md): no pool server; each process joins a DDS
// domain and pools live in keyed topics (pool shape, element values per pool kind,
// commit markers), reliable, TRANSIENT_LOCAL and KEEP_LAST, so a late joiner gets
// the current state from the writer itself. One event thread per transport takes
// what the readers received, assembles whole commits (client/dds/commit_assembler.hpp)
// and runs the subscription handlers. The C API stays out of this header: the .cpp
// reaches it through client/dds's wrapper (client/dds/dds_entity.hpp and its siblings).
//
// Swap barriers and the clock need no server either (client/dds/sync_channels.hpp):
// every member decides its barrier releases itself, and the participant with the
// lowest GUID alive is the clock reference. Writers carry credentials that readers
// check against the shared token and the default roles (client/dds/writer_rights.hpp).
// Not built: server counters (stats() throws), more than one writer per pool. See
// docs/DDS.md, "Not done yet".

#include <memory>

#include "client/transport.hpp"

namespace aquapool::client {

class DdsTransport final : public Transport {
 public:
  explicit DdsTransport(TransportOptions options);
  ~DdsTransport() override;
  DdsTransport(const DdsTransport&) = delete;
  DdsTransport& operator=(const DdsTransport&) = delete;

  void connect() override;
  void close() override;
  bool connected() const override;
  void set_connection_handler(std::function<void(const ConnectionEvent&)> handler) override;

  protocol::PoolInfo allocate(const protocol::Allocate& request) override;
  protocol::PoolInfo attach(const std::string& pool) override;
  std::vector<protocol::PoolInfo> list_pools() override;
  std::vector<protocol::StatsEntry> stats() override;
  void subscribe(const std::string& pool, SubscriptionHandlers handlers) override;
  void unsubscribe(const std::string& pool) override;
  protocol::WriteAck write(const std::string& pool, std::int64_t present_at_ns,
                           std::vector<protocol::ElementRange> ranges) override;
  ClockSample clock_ping() override;
  std::optional<protocol::BarrierRelease> barrier(const protocol::BarrierArrive& arrive,
                                                  std::chrono::milliseconds timeout) override;

  // This participant's GUID in hex, as barriers and logs name it; empty before connect().
  std::string member() const;
  // The GUID of the participant whose clock clock_ping() measures against now.
  std::string clock_reference() const;

 private:
  class Participant;
  std::unique_ptr<Participant> participant_;
};

// The Cyclone DDS XML a transport uses when TransportOptions::dds_config is empty:
// deploy/cyclonedds-loopback.xml of the data directory (client/data_files.hpp).
std::string default_dds_config_path();

}  // namespace aquapool::client
