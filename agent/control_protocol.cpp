#include "agent/control_protocol.hpp"

#include "protocol/auth_proof.hpp"

namespace aquapool::agent {

namespace {
constexpr char kDigits[] = "0123456789abcdef";

int digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

std::string to_hex(std::span<const std::uint8_t> bytes) {
  std::string out;
  for (const auto b : bytes) {
    out += kDigits[b >> 4];
    out += kDigits[b & 15];
  }
  return out;
}

template <std::size_t N>
std::optional<std::array<std::uint8_t, N>> from_hex(std::string_view hex) {
  if (hex.size() != 2 * N) return std::nullopt;
  std::array<std::uint8_t, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    const int high = digit(hex[2 * i]), low = digit(hex[2 * i + 1]);
    if (high < 0 || low < 0) return std::nullopt;
    out[i] = static_cast<std::uint8_t>(high * 16 + low);
  }
  return out;
}
template std::optional<protocol::Nonce> from_hex<protocol::kNonceSize>(std::string_view);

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
