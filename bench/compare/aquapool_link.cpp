#include "bench/compare/aquapool_link.hpp"

#include <optional>
#include <stdexcept>
#include <thread>

#include <unistd.h>

#include "bench/harness/dds_domain.hpp"
#include "bench/harness/server_under_test.hpp"
#include "client/client.hpp"

namespace aquapool::bench::compare {

using harness::ServerSpec;
using harness::ServerUnderTest;
using harness::bench_dds_domain;

namespace {

// address = "<port or domain>:<pool>"
struct AquapoolAddress {
  std::uint32_t number = 0;
  std::string pool;
};

AquapoolAddress parse_address(const std::string& address) {
  const auto colon = address.find(':');
  try {
    if (colon == std::string::npos || colon + 1 == address.size()) throw std::invalid_argument("no pool");
    std::size_t used = 0;
    const auto number = std::stoul(address.substr(0, colon), &used);
    if (used != colon || number > 65535) throw std::invalid_argument("bad number");
    return {static_cast<std::uint32_t>(number), address.substr(colon + 1)};
  } catch (const std::exception&) {
    throw std::runtime_error("aquapool address '" + address + "': expected PORT:POOL (tcp) or DOMAIN:POOL (dds)");
  }
}

client::ClientOptions client_options(const LinkOptions& options, const std::string& transport, std::uint32_t number,
                                     const std::string& role) {
  client::ClientOptions o;
  o.transport = transport;
  if (transport == "tcp") o.port = static_cast<std::uint16_t>(number);
  else o.dds_domain = number;
  o.dds_config = options.dds_config;
  o.client_name = "compare-" + role + "-" + std::to_string(getpid());
  o.role = role;
  o.request_timeout = options.timeout;
  o.connect_timeout = options.timeout;
  return o;
}

class AquapoolPublishingSide : public PublishingSide {
 public:
  AquapoolPublishingSide(const LinkOptions& options, const std::string& transport)
      : pool_name_("compare-" + std::to_string(getpid())) {
    std::uint32_t number = bench_dds_domain();
    if (transport == "tcp") {
      ServerSpec spec;
      spec.log_file = options.work_dir + "/aquapoold.log";
      server_.emplace(spec);
      number = server_->port();
    }
    address_ = std::to_string(number) + ":" + pool_name_;
    writer_ = std::make_unique<client::Client>(client_options(options, transport, number, "writer"));
    pool_ = writer_->allocate(pool_name_, protocol::PoolKind::Data, 1, options.payload_bytes);
  }

  std::string address() const override { return address_; }
  void publish(std::span<const std::byte> payload) override { writer_->write_element(*pool_, 0, payload); }
  std::optional<int> server_pid() const override {
    if (!server_) return std::nullopt;
    return server_->pid();
  }

 private:
  std::string pool_name_;
  std::optional<ServerUnderTest> server_;
  std::string address_;
  std::unique_ptr<client::Client> writer_;
  std::optional<client::PoolHandle> pool_;
};

class AquapoolReceivingSide : public ReceivingSide {
 public:
  AquapoolReceivingSide(const LinkOptions& options, const std::string& transport, const std::string& address,
                        PayloadHandler handler) {
    const auto where = parse_address(address);
    client_ = std::make_unique<client::Client>(client_options(options, transport, where.number, "node"));
    const auto pool = client_->attach(where.pool);
    client_->subscribe(pool, [handler = std::move(handler)](const pools::Pool& state, const protocol::Update&) {
      handler(state.element(0));
    });
  }

  void poll(std::chrono::milliseconds timeout) override { std::this_thread::sleep_for(timeout); }
  bool delivers_on_its_own_thread() const override { return true; }

 private:
  std::unique_ptr<client::Client> client_;
};

}  // namespace

std::unique_ptr<PublishingSide> start_aquapool_side(const LinkOptions& options, const std::string& transport) {
  return std::make_unique<AquapoolPublishingSide>(options, transport);
}

std::unique_ptr<ReceivingSide> connect_aquapool_receiver(const LinkOptions& options, const std::string& transport,
                                                         const std::string& address, PayloadHandler handler) {
  return std::make_unique<AquapoolReceivingSide>(options, transport, address, std::move(handler));
}

}  // namespace aquapool::bench::compare
