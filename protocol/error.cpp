#include "protocol/error.hpp"

namespace aquapool::protocol {

std::string_view error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::TruncatedHeader: return "truncated_header";
    case ErrorCode::TruncatedPayload: return "truncated_payload";
    case ErrorCode::BadMagic: return "bad_magic";
    case ErrorCode::UnsupportedVersion: return "unsupported_version";
    case ErrorCode::MessageTooLarge: return "message_too_large";
    case ErrorCode::UnknownType: return "unknown_type";
    case ErrorCode::MalformedPayload: return "malformed_payload";
    case ErrorCode::NotAuthenticated: return "not_authenticated";
    case ErrorCode::AuthFailed: return "auth_failed";
    case ErrorCode::PermissionDenied: return "permission_denied";
    case ErrorCode::UnknownPool: return "unknown_pool";
    case ErrorCode::PoolExists: return "pool_exists";
    case ErrorCode::IndexOutOfRange: return "index_out_of_range";
    case ErrorCode::WrongElementSize: return "wrong_element_size";
    case ErrorCode::InvalidArgument: return "invalid_argument";
    case ErrorCode::LimitExceeded: return "limit_exceeded";
    case ErrorCode::Timeout: return "timeout";
    case ErrorCode::UnexpectedMessage: return "unexpected_message";
    case ErrorCode::ShuttingDown: return "shutting_down";
    case ErrorCode::ConnectionClosed: return "connection_closed";
    case ErrorCode::HostNotFound: return "host_not_found";
    case ErrorCode::Unreachable: return "unreachable";
    case ErrorCode::Internal: return "internal";
  }
  return "unknown_error_code";
}

ProtocolError::ProtocolError(ErrorCode code, const std::string& message)
    : std::runtime_error(std::string(error_code_name(code)) + ": " + message), code_(code) {}

}  // namespace aquapool::protocol
