#include "bench/compare/link.hpp"

#include <stdexcept>

#include "bench/compare/aquapool_link.hpp"
#ifdef AQUAPOOL_BENCH_WITH_REDIS
#include "bench/compare/baselines/redis_link.hpp"
#endif
#ifdef AQUAPOOL_BENCH_WITH_ZMQ
#include "bench/compare/baselines/zmq_link.hpp"
#endif

namespace aquapool::bench::compare {

const std::vector<std::string>& compare_systems() {
  static const std::vector<std::string> systems{"aquapool-tcp", "aquapool-dds", "redis", "zeromq"};
  return systems;
}

std::optional<std::string> system_unavailable(const std::string& system) {
  if (system == "aquapool-tcp") return std::nullopt;
  if (system == "aquapool-dds") {
#ifdef AQUAPOOL_BENCH_WITH_DDS
    return std::nullopt;
#else
    return "not built: Cyclone DDS (cyclonedds-dev) was not found";
#endif
  }
  if (system == "redis") {
#ifdef AQUAPOOL_BENCH_WITH_REDIS
    return baselines::redis_unavailable();
#else
    return "not built: hiredis (libhiredis-dev) was not found";
#endif
  }
  if (system == "zeromq") {
#ifdef AQUAPOOL_BENCH_WITH_ZMQ
    return std::nullopt;
#else
    return "not built: libzmq (libzmq3-dev) was not found";
#endif
  }
  throw std::invalid_argument("unknown compared system '" + system +
                              "' (aquapool-tcp, aquapool-dds, redis, zeromq)");
}

std::unique_ptr<PublishingSide> start_publishing_side(const LinkOptions& options) {
  if (const auto why = system_unavailable(options.system)) throw std::runtime_error(options.system + ": " + *why);
  if (options.system == "aquapool-tcp") return start_aquapool_side(options, "tcp");
  if (options.system == "aquapool-dds") return start_aquapool_side(options, "dds");
#ifdef AQUAPOOL_BENCH_WITH_REDIS
  if (options.system == "redis") return baselines::start_redis_side(options);
#endif
#ifdef AQUAPOOL_BENCH_WITH_ZMQ
  if (options.system == "zeromq") return baselines::start_zmq_side(options);
#endif
  throw std::logic_error("no publishing side for " + options.system);
}

std::unique_ptr<ReceivingSide> connect_receiver(const LinkOptions& options, const std::string& address,
                                                PayloadHandler handler) {
  if (const auto why = system_unavailable(options.system)) throw std::runtime_error(options.system + ": " + *why);
  if (options.system == "aquapool-tcp") return connect_aquapool_receiver(options, "tcp", address, std::move(handler));
  if (options.system == "aquapool-dds") return connect_aquapool_receiver(options, "dds", address, std::move(handler));
#ifdef AQUAPOOL_BENCH_WITH_REDIS
  if (options.system == "redis") return baselines::connect_redis_receiver(options, address, std::move(handler));
#endif
#ifdef AQUAPOOL_BENCH_WITH_ZMQ
  if (options.system == "zeromq") return baselines::connect_zmq_receiver(options, address, std::move(handler));
#endif
  throw std::logic_error("no receiving side for " + options.system);
}

}  // namespace aquapool::bench::compare
