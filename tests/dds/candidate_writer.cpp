#include "tests/dds/candidate_writer.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "client/dds/writer_credentials.hpp"
#include "sync_topics.h"

namespace aquapool::client::dds {

CandidateWriter::CandidateWriter(dds_domainid_t domain, const std::string& token, const std::string& client_name) {
  participant_ = dds_create_participant(domain, nullptr, nullptr);
  if (participant_ < 0) throw std::runtime_error("creating the candidate writer's participant");
  dds_guid_t guid{};
  dds_get_guid(participant_, &guid);
  ParticipantGuid participant_guid{};
  std::copy(std::begin(guid.v), std::end(guid.v), participant_guid.begin());
  const auto credentials = writer_credentials(token, participant_guid, client_name, "node");
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const auto topic =
      dds_create_topic(participant_, &aquapool_dds_ClockCandidate_desc, "aquapool_clock_candidate", qos, nullptr);
  // Transient-local, so that a ping written before this reader matched is still seen.
  const auto requests =
      dds_create_topic(participant_, &aquapool_dds_ClockRequest_desc, "aquapool_clock_request", qos, nullptr);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 16);
  request_reader_ = dds_create_reader(participant_, requests, qos, nullptr);
  dds_qset_userdata(qos, credentials.data(), credentials.size());
  writer_ = dds_create_writer(participant_, topic, qos, nullptr);
  dds_delete_qos(qos);
  if (topic < 0 || writer_ < 0 || requests < 0 || request_reader_ < 0) {
    throw std::runtime_error("creating the candidate writer");
  }
}

CandidateWriter::~CandidateWriter() { leave(); }

void CandidateWriter::offer(const std::string& member) {
  aquapool_dds_ClockCandidate candidate{};
  candidate.member = const_cast<char*>(member.c_str());
  if (dds_write(writer_, &candidate) < 0) throw std::runtime_error("offering candidate " + member);
}

std::size_t CandidateWriter::pings_to(const std::string& member) {
  // A bare C take, as the rest of this stand-in: it is the other side of the wrapper.
  constexpr int32_t kBatch = 16;
  std::array<void*, kBatch> samples{};
  std::array<dds_sample_info_t, kBatch> infos{};
  for (;;) {
    samples[0] = nullptr;
    const dds_return_t taken = dds_take(request_reader_, samples.data(), infos.data(), kBatch, kBatch);
    if (taken < 0) throw std::runtime_error("taking the clock requests");
    for (int32_t i = 0; i < taken; ++i) {
      if (infos[static_cast<std::size_t>(i)].valid_data) {
        ++pings_[static_cast<const aquapool_dds_ClockRequest*>(samples[static_cast<std::size_t>(i)])->reference];
      }
    }
    if (taken > 0) dds_return_loan(request_reader_, samples.data(), taken);
    if (taken < kBatch) break;
  }
  return pings_[member];
}

void CandidateWriter::withdraw() {
  if (writer_ > 0) dds_delete(writer_);
  writer_ = 0;
}

void CandidateWriter::leave() {
  if (participant_ > 0) dds_delete(participant_);
  participant_ = 0;
  writer_ = 0;
  request_reader_ = 0;
}

}  // namespace aquapool::client::dds
