#include "client/tcp/client_handshake.hpp"

#include "protocol/auth_proof.hpp"

namespace aquapool::client::tcp {

using protocol::ErrorCode;

namespace {

std::string type_name(const protocol::Message& message) {
  return std::string(protocol::message_type_name(protocol::type_of(message)));
}

}  // namespace

ClientHandshake::ClientHandshake(std::string client_name, std::string role, std::string token,
                                 protocol::Nonce client_nonce, std::string peer)
    : client_name_(std::move(client_name)),
      role_(std::move(role)),
      token_(std::move(token)),
      client_nonce_(client_nonce),
      peer_(std::move(peer)) {}

std::variant<protocol::Handshake, protocol::Error> ClientHandshake::answer(const protocol::Message& challenge) {
  if (const auto* error = std::get_if<protocol::ErrorMessage>(&challenge)) {
    return protocol::Error{error->code, "the server refused the connection: " + error->message};
  }
  const auto* received = std::get_if<protocol::Challenge>(&challenge);
  if (received == nullptr) {
    return protocol::Error{ErrorCode::UnexpectedMessage, "expected Challenge, got " + type_name(challenge)};
  }
  server_nonce_ = received->server_nonce;
  return protocol::Handshake{client_name_, role_, client_nonce_,
                             protocol::client_proof(token_, server_nonce_, client_nonce_, client_name_, role_)};
}

std::optional<protocol::Error> ClientHandshake::check(const protocol::Message& welcome) const {
  if (const auto* error = std::get_if<protocol::ErrorMessage>(&welcome)) {
    return protocol::Error{error->code, "the server refused the handshake: " + error->message};
  }
  const auto* received = std::get_if<protocol::Welcome>(&welcome);
  if (received == nullptr) {
    return protocol::Error{ErrorCode::UnexpectedMessage, "expected Welcome, got " + type_name(welcome)};
  }
  if (received->server_proof != protocol::server_proof(token_, client_nonce_, server_nonce_)) {
    return protocol::Error{ErrorCode::AuthFailed,
                           "the server at " + peer_ + " could not prove it holds the same token"};
  }
  return std::nullopt;
}

}  // namespace aquapool::client::tcp
