#include "agent/control_protocol.hpp"

#include "protocol/auth_proof.hpp"
#include "protocol/hex.hpp"

namespace aquapool::agent {

using protocol::from_hex;
using protocol::to_hex;

nlohmann::json hello(const std::string& agent_name, const protocol::Nonce& agent_nonce) {
  return {{"agent", agent_name}, {"nonce", to_hex(agent_nonce)}};
}

nlohmann::json login(std::string_view token, const std::string& caller, const protocol::Nonce& agent_nonce,
                     const protocol::Nonce& caller_nonce) {
  const auto proof = protocol::client_proof(token, agent_nonce, caller_nonce, caller, kControlRole);
  return {{"name", caller}, {"nonce", to_hex(caller_nonce)}, {"proof", to_hex(proof)}};
}

std::optional<protocol::Handshake> parse_login(const nlohmann::json& login, std::string& error) {
  const auto text = [&](const char* field) -> std::optional<std::string> {
    if (!login.is_object() || !login.contains(field) || !login.at(field).is_string()) {
      error = "login: '" + std::string(field) + "' must be a string";
      return std::nullopt;
    }
    return login.at(field).get<std::string>();
  };
  const auto name = text("name");
  const auto nonce = name ? text("nonce") : std::nullopt;
  const auto proof = nonce ? text("proof") : std::nullopt;
  if (!proof) return std::nullopt;
  const auto caller_nonce = from_hex<protocol::kNonceSize>(*nonce);
  const auto proof_bytes = from_hex<protocol::kProofSize>(*proof);
  if (!caller_nonce || !proof_bytes) {
    error = "login: 'nonce' and 'proof' must be 64 hex digits each";
    return std::nullopt;
  }
  protocol::Handshake handshake;
  handshake.client_name = *name;
  handshake.role = std::string(kControlRole);
  handshake.client_nonce = *caller_nonce;
  handshake.proof = *proof_bytes;
  return handshake;
}

}  // namespace aquapool::agent
