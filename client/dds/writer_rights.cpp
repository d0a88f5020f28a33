#include "client/dds/writer_rights.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

namespace aquapool::client::dds {

bool WriterRights::may_write(dds_entity_t reader, dds_instance_handle_t publication, std::string_view pool) {
  return check(reader, publication, pool, Need::Write);
}

bool WriterRights::may_allocate(dds_entity_t reader, dds_instance_handle_t publication, std::string_view pool) {
  return check(reader, publication, pool, Need::Allocate);
}

bool WriterRights::authenticated(dds_entity_t reader, dds_instance_handle_t publication, std::string_view what) {
  return check(reader, publication, what, Need::Token);
}

bool WriterRights::check(dds_entity_t reader, dds_instance_handle_t publication, std::string_view subject,
                         Need need) {
  std::lock_guard lock(mutex_);
  const Writer* found = writer(reader, publication);
  std::string refusal;
  if (found == nullptr) {
    // Unmatched by now (it left between the sample and this question): unverifiable.
    refusal = "its writer is no longer known";
  } else if (!found->identity.proven) {
    refusal = found->identity.problem;
  } else if (need != Need::Token) {
    const auto* role = rights_.find(found->identity.role);
    if (role == nullptr) {
      refusal = "role '" + found->identity.role + "' is not known";
    } else if (need == Need::Write && !role->can_write(subject)) {
      refusal = "role '" + found->identity.role + "' may not write it";
    } else if (need == Need::Allocate && !role->allocate) {
      refusal = "role '" + found->identity.role + "' may not allocate pools";
    }
  }
  if (refusal.empty()) return true;
  // Keyed by the reason too: "no longer known" may come before the real reason does.
  if (warned_.emplace(publication, std::string(subject) + '\n' + refusal).second) {
    const bool named = found != nullptr && !found->identity.client_name.empty();
    spdlog::warn("DDS: '{}': dropping what writer '{}' (participant {}) sends: {}", subject,
                 named ? found->identity.client_name : "unnamed", found ? found->participant : "unknown", refusal);
  }
  return false;
}

// Caller holds mutex_.
const WriterRights::Writer* WriterRights::writer(dds_entity_t reader, dds_instance_handle_t publication) {
  if (const auto found = writers_.find(publication); found != writers_.end()) return &found->second;
  dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, publication);
  if (endpoint == nullptr) return nullptr;
  Writer entry;
  ParticipantGuid guid{};
  std::copy(std::begin(endpoint->participant_key.v), std::end(endpoint->participant_key.v), guid.begin());
  entry.participant = guid_hex(guid);
  void* data = nullptr;
  std::size_t size = 0;
  std::string user_data;
  if (endpoint->qos != nullptr && dds_qget_userdata(endpoint->qos, &data, &size) && data != nullptr) {
    user_data.assign(static_cast<const char*>(data), size);
    dds_free(data);
  }
  dds_builtintopic_free_endpoint(endpoint);
  entry.identity = check_writer_credentials(token_, guid, user_data);
  return &writers_.emplace(publication, std::move(entry)).first->second;
}

}  // namespace aquapool::client::dds
