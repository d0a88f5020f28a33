#include "client/dds/writer_credentials.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include <openssl/crypto.h>

#include "protocol/auth_proof.hpp"

namespace aquapool::client::dds {

namespace {

constexpr std::string_view kHeader = "aquapool-credentials 1";

protocol::Nonce guid_nonce(const ParticipantGuid& guid) {
  protocol::Nonce nonce{};
  std::copy(guid.begin(), guid.end(), nonce.begin());
  return nonce;
}

protocol::Proof proof_for(std::string_view token, const ParticipantGuid& guid, std::string_view client_name,
                          std::string_view role) {
  return protocol::client_proof(token, guid_nonce(guid), protocol::Nonce{}, client_name, role);
}

std::string hex(const std::uint8_t* bytes, std::size_t size) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < size; ++i) {
    out.push_back(kDigits[bytes[i] >> 4]);
    out.push_back(kDigits[bytes[i] & 0x0f]);
  }
  return out;
}

std::optional<protocol::Proof> parse_proof(std::string_view text) {
  protocol::Proof proof{};
  if (text.size() != proof.size() * 2) return std::nullopt;
  const auto digit = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  };
  for (std::size_t i = 0; i < proof.size(); ++i) {
    const int high = digit(text[2 * i]);
    const int low = digit(text[2 * i + 1]);
    if (high < 0 || low < 0) return std::nullopt;
    proof[i] = static_cast<std::uint8_t>(high * 16 + low);
  }
  return proof;
}

std::vector<std::string_view> lines(std::string_view text) {
  std::vector<std::string_view> out;
  while (!text.empty()) {
    const auto end = text.find('\n');
    out.push_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return out;
}

}  // namespace

std::string writer_credentials(std::string_view token, const ParticipantGuid& guid, std::string_view client_name,
                               std::string_view role) {
  const auto proof = proof_for(token, guid, client_name, role);
  std::string out(kHeader);
  out.append("\n").append(client_name).append("\n").append(role).append("\n").append(hex(proof.data(), proof.size()));
  return out;
}

WriterIdentity check_writer_credentials(std::string_view token, const ParticipantGuid& guid,
                                        std::string_view user_data) {
  WriterIdentity identity;
  if (user_data.empty()) {
    identity.problem = "it carries no aquapool credentials";
    return identity;
  }
  const auto fields = lines(user_data);
  if (fields.size() != 4 || fields[0] != kHeader) {
    identity.problem = "its credentials are malformed";
    return identity;
  }
  identity.client_name = fields[1];
  identity.role = fields[2];
  const auto claimed = parse_proof(fields[3]);
  if (!claimed) {
    identity.problem = "its credentials are malformed";
    return identity;
  }
  const auto expected = proof_for(token, guid, identity.client_name, identity.role);
  identity.proven = CRYPTO_memcmp(expected.data(), claimed->data(), expected.size()) == 0;
  if (!identity.proven) identity.problem = "its proof does not match this process's token";
  return identity;
}

std::string guid_hex(const ParticipantGuid& guid) { return hex(guid.data(), guid.size()); }

}  // namespace aquapool::client::dds
