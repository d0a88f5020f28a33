#pragma once
// Typed protocol errors. Every failure a peer can cause has its own code, and every
// error carries a message naming what was wrong (the field, the value, the limit).

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace aquapool::protocol {

enum class ErrorCode : std::uint16_t {
  // Framing and decoding.
  TruncatedHeader = 1,
  TruncatedPayload = 2,
  BadMagic = 3,
  UnsupportedVersion = 4,
  MessageTooLarge = 5,
  UnknownType = 6,
  MalformedPayload = 7,
  // Session and pool semantics.
  NotAuthenticated = 20,
  AuthFailed = 21,
  PermissionDenied = 22,
  UnknownPool = 23,
  PoolExists = 24,
  IndexOutOfRange = 26,
  WrongElementSize = 27,
  InvalidArgument = 28,
  LimitExceeded = 29,
  Timeout = 30,
  UnexpectedMessage = 31,
  ShuttingDown = 32,
  // A connection's end as the client library sees it; no server sends these. The
  // connection closed (the server closed it, or it broke) before the reply; the host
  // name did not resolve; no connection could be made to the address it resolved to.
  ConnectionClosed = 33,
  HostNotFound = 34,
  Unreachable = 35,
  Internal = 99,
};

// "bad_magic", "index_out_of_range", ...: stable names for logs, metrics and tests.
std::string_view error_code_name(ErrorCode code);

struct Error {
  ErrorCode code{ErrorCode::Internal};
  std::string message;
};

// Thrown by the client library and by configuration loaders; the protocol decoder
// itself never throws, it returns a DecodeResult.
class ProtocolError : public std::runtime_error {
 public:
  ProtocolError(ErrorCode code, const std::string& message);
  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace aquapool::protocol
