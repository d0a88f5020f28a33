#pragma once
// Who wrote a DDS sample, and whether the token proves it (docs/DDS.md, "Rights").
// Every writer of a DdsTransport carries its participant's credentials in its
// USER_DATA QoS: client name, role and the handshake proof of protocol/auth_proof.hpp
// made with the shared token, over the participant's GUID in place of the server's
// nonce (there is no server to hand one out). A reader holding the same token
// recomputes the proof from the GUID the sample came from, so credentials copied onto
// another participant do not verify. Pure computation, no DDS.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace aquapool::client::dds {

using ParticipantGuid = std::array<std::uint8_t, 16>;

// The USER_DATA bytes a participant's writers carry.
std::string writer_credentials(std::string_view token, const ParticipantGuid& guid, std::string_view client_name,
                               std::string_view role);

struct WriterIdentity {
  std::string client_name;
  std::string role;
  bool proven = false;
  std::string problem;  // why not proven: no credentials, malformed, wrong token
};

// Checks the USER_DATA of a writer of participant `guid` against this process's token.
WriterIdentity check_writer_credentials(std::string_view token, const ParticipantGuid& guid,
                                        std::string_view user_data);

// The GUID as 32 hex digits: how members and writers are named in logs and topics.
std::string guid_hex(const ParticipantGuid& guid);

}  // namespace aquapool::client::dds
