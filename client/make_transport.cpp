#include <stdexcept>

#include "client/tcp_transport.hpp"
#include "client/transport.hpp"
#if AQUAPOOL_WITH_DDS
#include "client/dds/dds_transport.hpp"
#endif

namespace aquapool::client {

std::unique_ptr<Transport> make_transport(const std::string& name, const TransportOptions& options) {
  if (name == "tcp") return std::make_unique<TcpTransport>(options);
#if AQUAPOOL_WITH_DDS
  if (name == "dds") return std::make_unique<DdsTransport>(options);
  throw std::invalid_argument("unknown transport '" + name + "' (known: tcp, dds)");
#else
  throw std::invalid_argument("unknown transport '" + name + "' (known: tcp; dds needs a build with Cyclone DDS)");
#endif
}

}  // namespace aquapool::client
