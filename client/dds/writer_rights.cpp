#include "client/dds/writer_rights.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "client/dds/dds_qos.hpp"
#include "client/dds/take_samples.hpp"
#include "protocol/error.hpp"

namespace aquapool::client::dds {

WriterRights::WriterRights(const Entity& participant, std::string token, protocol::AccessRights rights)
    : token_(std::move(token)),
      rights_(std::move(rights)),
      publications_(create_builtin_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION)) {}

void WriterRights::close() {
  std::lock_guard lock(mutex_);
  publications_.reset();
}

bool WriterRights::may_write(dds_instance_handle_t publication, std::string_view pool) {
  return check(publication, pool, Need::Write);
}

bool WriterRights::may_allocate(dds_instance_handle_t publication, std::string_view pool) {
  return check(publication, pool, Need::Allocate);
}

bool WriterRights::authenticated(dds_instance_handle_t publication, std::string_view what) {
  return check(publication, what, Need::Token);
}

bool WriterRights::check(dds_instance_handle_t publication, std::string_view subject, Need need) {
  std::lock_guard lock(mutex_);
  const Writer* found = writer(publication);
  std::string refusal;
  if (found == nullptr) {
    refusal = "its writer was never announced on DCPSPublication";
  } else if (!found->identity.proven) {
    refusal = found->identity.problem;
  } else if (need != Need::Token) {
    const auto* role = rights_.find(found->identity.role);
    if (role == nullptr) {
      refusal = "role '" + found->identity.role + "' is not known";
    } else if (need == Need::Write && !role->can_write(subject)) {
      refusal = "role '" + found->identity.role + "' may not write it";
    } else if (need == Need::Allocate && !role->can_allocate(subject)) {
      refusal = "role '" + found->identity.role + "' may not allocate it";
    }
  }
  if (refusal.empty()) return true;
  if (warned_.emplace(publication, std::string(subject) + '\n' + refusal).second) {
    const bool named = found != nullptr && !found->identity.client_name.empty();
    spdlog::warn("DDS: '{}': dropping what writer '{}' (participant {}) sends: {}", subject,
                 named ? found->identity.client_name : "unnamed", found ? found->participant : "unknown", refusal);
  }
  return false;
}

// Caller holds mutex_.
const WriterRights::Writer* WriterRights::writer(dds_instance_handle_t publication) {
  auto found = writers_.find(publication);
  if (found == writers_.end()) {
    // Announced before its first sample could reach a reader: a miss means not taken yet.
    learn_publications();
    found = writers_.find(publication);
  }
  return found == writers_.end() ? nullptr : &found->second;
}

void WriterRights::learn_publications() {
  if (!publications_) return;
  const auto now = std::chrono::steady_clock::now();
  take_samples<dds_builtintopic_endpoint_t>(publications_, [&](const dds_builtintopic_endpoint_t& endpoint,
                                                               const dds_sample_info_t& info) {
    if (info.valid_data && !writers_.contains(info.instance_handle)) {
      Writer entry;
      ParticipantGuid guid{};
      std::copy(std::begin(endpoint.participant_key.v), std::end(endpoint.participant_key.v), guid.begin());
      entry.participant = guid_hex(guid);
      const auto user_data = endpoint.qos != nullptr ? user_data_of(*endpoint.qos) : std::nullopt;
      entry.identity = check_writer_credentials(token_, guid, user_data.value_or(""));
      writers_.emplace(info.instance_handle, std::move(entry));
    }
    if (info.instance_state != DDS_IST_ALIVE) {
      if (const auto gone = writers_.find(info.instance_handle); gone != writers_.end() && !gone->second.left) {
        gone->second.left = now;
      }
    }
  });
  for (auto it = writers_.begin(); it != writers_.end();) {
    if (!it->second.left || now - *it->second.left <= kRemembered) {
      ++it;
      continue;
    }
    const auto handle = it->first;
    std::erase_if(warned_, [&](const auto& warning) { return warning.first == handle; });
    it = writers_.erase(it);
  }
}

}  // namespace aquapool::client::dds
