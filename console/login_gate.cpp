#include "console/login_gate.hpp"

#include <algorithm>

namespace aquapool::console {
namespace {

std::string to_hex(const std::uint8_t* bytes, std::size_t n) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    out += kDigits[bytes[i] >> 4];
    out += kDigits[bytes[i] & 15];
  }
  return out;
}

template <std::size_t N>
std::optional<std::array<std::uint8_t, N>> from_hex(std::string_view hex) {
  if (hex.size() != 2 * N) return std::nullopt;
  const auto digit = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  };
  std::array<std::uint8_t, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    const int hi = digit(hex[2 * i]), lo = digit(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return out;
}

std::string fresh_hex() {
  const auto nonce = server::Authenticator::fresh_nonce();
  return to_hex(nonce.data(), nonce.size());
}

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
