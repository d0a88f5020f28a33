// WriterRights against real Cyclone DDS participants of one process: a sample is
// checked by the writer it came from even after that writer left, which is how a
// barrier arrival of a member that was released and closed at once still counts.
#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

#include <dds/dds.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "client/dds/writer_credentials.hpp"
#include "client/dds/writer_rights.hpp"
#include "protocol/access_rights.hpp"
#include "sync_topics.h"

namespace aquapool::client::dds {
namespace {

using namespace std::chrono_literals;

dds_domainid_t test_domain() { return 1 + static_cast<dds_domainid_t>(getpid()) % 200; }

dds_qos_t* durable_qos() {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  return qos;
}

// A participant with one clock-candidate writer carrying credentials made with `token`.
class CandidateWriter {
 public:
  CandidateWriter(const std::string& token, const std::string& name) {
    participant_ = dds_create_participant(test_domain(), nullptr, nullptr);
    EXPECT_GT(participant_, 0);
    dds_guid_t guid{};
    dds_get_guid(participant_, &guid);
    ParticipantGuid participant_guid{};
    std::copy(std::begin(guid.v), std::end(guid.v), participant_guid.begin());
    const auto credentials = writer_credentials(token, participant_guid, name, "node");
    dds_qos_t* qos = durable_qos();
    const auto topic = dds_create_topic(participant_, &aquapool_dds_ClockCandidate_desc, "aquapool_clock_candidate",
                                        qos, nullptr);
    dds_qset_userdata(qos, credentials.data(), credentials.size());
    writer_ = dds_create_writer(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    EXPECT_GT(writer_, 0);
  }
  ~CandidateWriter() { leave(); }
  CandidateWriter(const CandidateWriter&) = delete;
  CandidateWriter& operator=(const CandidateWriter&) = delete;

  void offer(const std::string& member) {
    aquapool_dds_ClockCandidate candidate{};
    candidate.member = const_cast<char*>(member.c_str());
    ASSERT_GE(dds_write(writer_, &candidate), 0);
  }
  void leave() {
    if (participant_ > 0) dds_delete(participant_);
    participant_ = 0;
  }

 private:
  dds_entity_t participant_ = 0;
  dds_entity_t writer_ = 0;
};

class WriterRightsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    participant_ = dds_create_participant(test_domain(), nullptr, nullptr);
    ASSERT_GT(participant_, 0);
    dds_qos_t* qos = durable_qos();
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 16);
    const auto topic = dds_create_topic(participant_, &aquapool_dds_ClockCandidate_desc, "aquapool_clock_candidate",
                                        qos, nullptr);
    reader_ = dds_create_reader(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    ASSERT_GT(reader_, 0);
  }
  void TearDown() override { dds_delete(participant_); }

  // The publication handle of the one sample `member` offered, taken once it is there.
  dds_instance_handle_t take_offer_of(const std::string& member) {
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (std::chrono::steady_clock::now() < deadline) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info{};
      while (dds_take(reader_, samples, &info, 1, 1) > 0) {
        const auto* sample = static_cast<const aquapool_dds_ClockCandidate*>(samples[0]);
        const bool wanted = info.valid_data && member == sample->member;
        const auto handle = info.publication_handle;
        dds_return_loan(reader_, samples, 1);
        if (wanted) return handle;
      }
      std::this_thread::sleep_for(5ms);
    }
    ADD_FAILURE() << "no sample offered by " << member;
    return 0;
  }

  // Holds until the writer's sample sits in the reader, so that it is there before the
  // writer leaves (a late-joining reader would get nothing from a writer that left).
  void wait_until_held() {
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (std::chrono::steady_clock::now() < deadline) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info{};
      if (dds_read(reader_, samples, &info, 1, 1) > 0) {
        dds_return_loan(reader_, samples, 1);
        return;
      }
      std::this_thread::sleep_for(5ms);
    }
    FAIL() << "the writer's sample never reached the reader";
  }

  dds_entity_t participant_ = 0;
  dds_entity_t reader_ = 0;
};

TEST_F(WriterRightsTest, ASampleIsCheckedByItsWriterAfterTheWriterLeft) {
  WriterRights rights(participant_, "shared-token", protocol::AccessRights::defaults());
  CandidateWriter writer("shared-token", "short-lived");
  writer.offer("member-a");
  wait_until_held();
  writer.leave();
  EXPECT_TRUE(rights.authenticated(take_offer_of("member-a"), "clock reference"));
}

TEST_F(WriterRightsTest, AWriterWithAnotherTokenStaysRefusedAfterItLeft) {
  WriterRights rights(participant_, "shared-token", protocol::AccessRights::defaults());
  CandidateWriter writer("guessed-token", "forger");
  writer.offer("member-f");
  wait_until_held();
  writer.leave();
  EXPECT_FALSE(rights.authenticated(take_offer_of("member-f"), "clock reference"));
}

TEST_F(WriterRightsTest, APublicationNeverAnnouncedIsRefused) {
  WriterRights rights(participant_, "", protocol::AccessRights::defaults());
  EXPECT_FALSE(rights.authenticated(0x5eed, "clock reference"));
}

}  // namespace
}  // namespace aquapool::client::dds
