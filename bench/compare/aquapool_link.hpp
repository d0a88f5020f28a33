#pragma once
// aquapool's two transports as compared systems: the writer is a Client that commits
// the payload as the one element of a data pool; a receiver is a Client subscribed to
// it that takes each state from its replica, as a render node does.

#include <memory>
#include <string>

#include "bench/compare/link.hpp"

namespace aquapool::bench::compare {

// transport: "tcp" (starts an aquapoold) or "dds" (no server; a domain of its own).
std::unique_ptr<PublishingSide> start_aquapool_side(const LinkOptions& options, const std::string& transport);
std::unique_ptr<ReceivingSide> connect_aquapool_receiver(const LinkOptions& options, const std::string& transport,
                                                         const std::string& address, PayloadHandler handler);

}  // namespace aquapool::bench::compare
