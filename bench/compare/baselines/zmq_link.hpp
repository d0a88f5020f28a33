#pragma once
// ZeroMQ PUB/SUB as a compared system: brokerless; the bench's PUB socket binds an
// ephemeral port on tcp://127.0.0.1, each receiver's SUB socket connects to it and
// subscribes to everything. Built only where libzmq was found (AQUAPOOL_WITH_ZMQ).

#include <memory>
#include <string>

#include "bench/compare/link.hpp"

namespace aquapool::bench::compare::baselines {

std::unique_ptr<PublishingSide> start_zmq_side(const LinkOptions& options);
std::unique_ptr<ReceivingSide> connect_zmq_receiver(const LinkOptions& options, const std::string& address,
                                                    PayloadHandler handler);

}  // namespace aquapool::bench::compare::baselines
