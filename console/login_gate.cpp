#include "console/login_gate.hpp"

#include <algorithm>

#include "protocol/auth_proof.hpp"
#include "protocol/hex.hpp"

namespace aquapool::console {
namespace {

using protocol::from_hex;

std::string fresh_hex() { return protocol::to_hex(protocol::fresh_nonce()); }

}  // namespace

std::string LoginGate::challenge(std::int64_t now_ns) {
  std::erase_if(challenges_, [&](const Issued& c) { return c.expires_ns <= now_ns; });
  if (challenges_.size() >= kMaxChallenges) challenges_.pop_front();
  challenges_.push_back({fresh_hex(), now_ns + std::chrono::nanoseconds(kChallengeLife).count()});
  return challenges_.back().value;
}

std::optional<std::string> LoginGate::log_in(std::string_view nonce_hex, std::string_view client_nonce_hex,
                                             std::string_view proof_hex, std::int64_t now_ns) {
  const auto issued = std::find_if(challenges_.begin(), challenges_.end(), [&](const Issued& c) {
    return c.value == nonce_hex && c.expires_ns > now_ns;
  });
  if (issued == challenges_.end()) return std::nullopt;
  challenges_.erase(issued);  // whatever the proof, this nonce has been used
  const auto server_nonce = from_hex<protocol::kNonceSize>(nonce_hex);
  const auto client_nonce = from_hex<protocol::kNonceSize>(client_nonce_hex);
  const auto proof = from_hex<protocol::kProofSize>(proof_hex);
  if (!server_nonce || !client_nonce || !proof) return std::nullopt;
  const protocol::Handshake handshake{.client_name = std::string(kLoginName), .role = std::string(kLoginRole),
                                      .client_nonce = *client_nonce, .proof = *proof};
  if (!authenticator_.verify(handshake, *server_nonce)) return std::nullopt;
  std::erase_if(sessions_, [&](const Issued& s) { return s.expires_ns <= now_ns; });
  if (sessions_.size() >= kMaxSessions) sessions_.pop_front();
  sessions_.push_back({fresh_hex(), now_ns + std::chrono::nanoseconds(kSessionLife).count()});
  return sessions_.back().value;
}

bool LoginGate::admits(std::string_view cookie_header, std::int64_t now_ns) const {
  if (!required()) return true;
  // Cookie: a=1; aquapool_console=<hex>; b=2
  const std::string key = std::string(kSessionCookie) + "=";
  for (std::size_t at = 0; at < cookie_header.size();) {
    const std::size_t end = std::min(cookie_header.find(';', at), cookie_header.size());
    std::string_view pair = cookie_header.substr(at, end - at);
    while (!pair.empty() && pair.front() == ' ') pair.remove_prefix(1);
    if (pair.starts_with(key)) {
      const auto value = pair.substr(key.size());
      if (std::any_of(sessions_.begin(), sessions_.end(),
                      [&](const Issued& s) { return s.value == value && s.expires_ns > now_ns; })) {
        return true;
      }
    }
    at = end + 1;
  }
  return false;
}

}  // namespace aquapool::console
