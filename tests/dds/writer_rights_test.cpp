// WriterRights against real Cyclone DDS participants of one process: a sample is
// checked by the writer it came from even after that writer left, which is how a
// barrier arrival of a member that was released and closed at once still counts.
#include <optional>
#include <string>

#include <dds/dds.h>
#include <gtest/gtest.h>

#include "client/dds/dds_entity.hpp"
#include "client/dds/dds_transport.hpp"
#include "client/dds/writer_rights.hpp"
#include "protocol/access_rights.hpp"
#include "sync_topics.h"
#include "tests/dds/candidate_writer.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"

namespace aquapool::client::dds {
namespace {

constexpr const char* kToken = "shared-token";

class WriterRightsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    TransportOptions options;
    options.dds_domain = test::test_dds_domain();
    domain_ = static_cast<dds_domainid_t>(options.dds_domain);
    opener_.emplace(options);  // opens the domain with the project's loopback config
    opener_->connect();
    participant_ = create_participant(domain_, default_dds_config_path());
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 16);
    const auto topic = dds_create_topic(participant_.get(), &aquapool_dds_ClockCandidate_desc, "aquapool_clock_candidate",
                                        qos, nullptr);
    reader_ = dds_create_reader(participant_.get(), topic, qos, nullptr);
    dds_delete_qos(qos);
    ASSERT_GT(reader_, 0);
    rights_.emplace(participant_, kToken, protocol::AccessRights::defaults());
  }
  void TearDown() override {
    rights_.reset();
    participant_.reset();
  }

  // Whether this participant's rights let through the one sample a writer with
  // `token` offered, asked after the writer's participant was deleted.
  bool accepted_after_its_writer_left(const std::string& token, const std::string& member) {
    CandidateWriter writer(domain_, token, "short-lived");
    writer.offer(member);
    // The sample must be held before the writer leaves: a reader that matched later
    // would get nothing from a writer that is gone.
    const auto held = test::eventually("the sample of " + member + " to reach the reader", [&] { return holds(member); });
    if (!held) {
      ADD_FAILURE() << held.message();
      return false;
    }
    writer.leave();
    return rights_->authenticated(take_publication_of(member), "clock reference");
  }

  std::optional<WriterRights> rights_;

 private:
  // Reads (without taking) or takes the reader's samples, looking for `member`'s.
  std::optional<dds_instance_handle_t> find(const std::string& member, bool take) {
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    const auto n = take ? dds_take(reader_, samples, infos, 16, 16) : dds_read(reader_, samples, infos, 16, 16);
    std::optional<dds_instance_handle_t> found;
    for (int i = 0; i < n; ++i) {
      const auto* sample = static_cast<const aquapool_dds_ClockCandidate*>(samples[i]);
      if (infos[i].valid_data && member == sample->member) found = infos[i].publication_handle;
    }
    if (n > 0) dds_return_loan(reader_, samples, n);
    return found;
  }
  bool holds(const std::string& member) { return find(member, false).has_value(); }
  dds_instance_handle_t take_publication_of(const std::string& member) {
    const auto found = find(member, true);
    EXPECT_TRUE(found) << "the sample of " << member << " was not there to take";
    return found.value_or(0);
  }

  dds_domainid_t domain_ = 0;
  std::optional<DdsTransport> opener_;
  Entity participant_;
  dds_entity_t reader_ = 0;
};

TEST_F(WriterRightsTest, ASampleIsCheckedByItsWriterAfterTheWriterLeft) {
  EXPECT_TRUE(accepted_after_its_writer_left(kToken, "member-a"));
}

TEST_F(WriterRightsTest, AWriterWithAnotherTokenStaysRefusedAfterItLeft) {
  EXPECT_FALSE(accepted_after_its_writer_left("guessed-token", "member-f"));
}

TEST_F(WriterRightsTest, APublicationNeverAnnouncedIsRefused) {
  EXPECT_FALSE(rights_->authenticated(0x5eed, "clock reference"));
}

}  // namespace
}  // namespace aquapool::client::dds
