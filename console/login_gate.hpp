#pragma once
// Who may see the room when the console listens beyond loopback: the pool server's
// challenge–response (docs/PROTOCOL.md "Session", protocol/auth_proof.hpp), carried
// over HTTP. The browser asks for a challenge (a fresh server nonce), signs it with the
// token the operator types in — proof = client_proof(token, nonce, client_nonce,
// "console", "viewer"), the handshake's own HMAC — and posts the proof; a good proof
// gets a session cookie. The token never crosses the wire, and each nonce works once.
//
// Without a token (a loopback console) there is no login and everyone is admitted.
// Bounded: at most kMaxChallenges outstanding nonces (kChallengeLife each) and
// kMaxSessions sessions (kSessionLife each); the oldest go first.
//
// Socket-free: the caller passes the time. Not thread-safe; the console's I/O thread
// owns it.

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

#include "server/authenticator.hpp"

namespace aquapool::console {

inline constexpr std::string_view kSessionCookie = "aquapool_console";
inline constexpr std::string_view kLoginName = "console";
inline constexpr std::string_view kLoginRole = "viewer";

class LoginGate {
 public:
  static constexpr std::size_t kMaxChallenges = 64, kMaxSessions = 256;
  static constexpr std::chrono::seconds kChallengeLife{60};
  static constexpr std::chrono::hours kSessionLife{12};

  explicit LoginGate(std::string token) : authenticator_(std::move(token)) {}

  bool required() const { return authenticator_.has_token(); }
  // A fresh nonce, 64 hex digits.
  std::string challenge(std::int64_t now_ns);
  // The session cookie's value for a good proof over an outstanding challenge; nullopt
  // for anything else (unknown or used nonce, malformed hex, wrong proof).
  std::optional<std::string> log_in(std::string_view nonce_hex, std::string_view client_nonce_hex,
                                    std::string_view proof_hex, std::int64_t now_ns);
  // Whether a request with this Cookie header may see the room.
  bool admits(std::string_view cookie_header, std::int64_t now_ns) const;

 private:
  struct Issued {
    std::string value;
    std::int64_t expires_ns;
  };
  server::Authenticator authenticator_;
  std::deque<Issued> challenges_, sessions_;
};

}  // namespace aquapool::console
