#pragma once
// The agent's control protocol (docs/AGENT.md): one JSON object a line over TCP, after
// the same challenge–response as aquapoold's handshake (protocol/auth_proof.hpp), so a
// caller proves it holds the token and the agent proves it back, and a proof recorded
// on one connection is worthless on the next (each has a fresh nonce).
//
//   agent → {"agent": NAME, "nonce": HEX}
//   caller → {"name": CALLER, "nonce": HEX, "proof": HEX}
//   agent → {"ok": true, "proof": HEX}   or {"ok": false, "error": "..."} and closes
//   caller → {"op": "status" | "start" | "stop" | "restart" | "logs" | "stop_all", ...}
//   agent → {"ok": true, ...} or {"ok": false, "error": "..."}
//
// Pure functions: no sockets.

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "protocol/messages.hpp"

namespace aquapool::agent {

// The role the proofs are made for: a caller of an agent, not a pool client.
inline constexpr std::string_view kControlRole = "agent-control";
// A line longer than this is a protocol error (a start request with its argv fits).
inline constexpr std::size_t kMaxLine = 64 * 1024;

nlohmann::json hello(const std::string& agent_name, const protocol::Nonce& agent_nonce);
nlohmann::json login(std::string_view token, const std::string& caller, const protocol::Nonce& agent_nonce,
                     const protocol::Nonce& caller_nonce);

// The caller's login as a handshake the server's Authenticator checks; nullopt (with
// `error` set) for a malformed one.
std::optional<protocol::Handshake> parse_login(const nlohmann::json& login, std::string& error);

}  // namespace aquapool::agent
