// The Cyclone DDS wrapper of client/dds against a real domain of this process: a
// failing C call is a DdsError that names the call and keeps the client's error code,
// an entity is deleted exactly once, when its owner lets go, and never before what was
// made in it.
#include "client/dds/dds_entity.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <dds/dds.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "client/dds/dds_call.hpp"
#include "client/dds/dds_qos.hpp"
#include "client/dds/dds_transport.hpp"
#include "client/dds/dds_waitset.hpp"
#include "client/dds/take_samples.hpp"
#include "sync_topics.h"

namespace aquapool::client::dds {
namespace {

using protocol::ErrorCode;

// A domain of this process's own, so parallel test processes do not meet.
dds_domainid_t test_domain(int offset = 0) { return static_cast<dds_domainid_t>(1 + (getpid() + offset) % 200); }

// Whether Cyclone still knows `handle`: every entity but the root has a parent.
bool alive(dds_entity_t handle) { return dds_get_parent(handle) > 0; }

Entity heartbeat_topic(const Entity& participant) {
  Qos qos;
  qos.reliable(std::chrono::seconds(1)).keep_last(1);
  return create_topic(participant, aquapool_dds_Heartbeat_desc, "aquapool_heartbeat", qos.get());
}

TEST(DdsEntityTest, AFailingCallThrowsADdsErrorNamingTheCallAndTheTransportsCode) {
  const Entity none;  // owns nothing: every call on it fails in Cyclone
  const struct {
    const char* what;
    std::function<void()> call;
    const char* c_function;
    ErrorCode code;
  } cases[] = {
      {"a topic without a participant", [&] { create_topic(none, aquapool_dds_Heartbeat_desc, "t", nullptr); },
       "dds_create_topic", ErrorCode::Internal},
      {"a built-in reader without a participant",
       [&] { create_builtin_reader(none, DDS_BUILTIN_TOPIC_DCPSPUBLICATION); }, "dds_create_reader",
       ErrorCode::Internal},
      {"a reader without a topic", [&] { create_reader(none, nullptr); }, "dds_get_parent", ErrorCode::Internal},
      {"a waitset without a participant", [&] { Waitset waitset(none); }, "dds_create_waitset", ErrorCode::Internal},
      {"a guard condition without a participant", [&] { create_guard_condition(none); },
       "dds_create_guardcondition", ErrorCode::Internal},
      {"a write without a writer", [&] { write(none, nullptr, "writing nothing"); }, "dds_write", ErrorCode::Timeout},
      {"a GUID without an entity", [&] { guid_of(none); }, "dds_get_guid", ErrorCode::Internal},
      {"a take without a reader",
       [&] { take_samples<aquapool_dds_Heartbeat>(none, [](const auto&, const auto&) {}); }, "dds_take",
       ErrorCode::Internal},
  };
  for (const auto& c : cases) {
    try {
      c.call();
      ADD_FAILURE() << c.what << ": no error";
    } catch (const DdsError& error) {
      EXPECT_EQ(error.call(), c.c_function) << c.what;
      EXPECT_EQ(error.code(), c.code) << c.what;
      EXPECT_LT(error.retcode(), 0) << c.what;
      const std::string message = error.what();
      EXPECT_NE(message.find(std::string("(") + c.c_function + "): " + dds_strretcode(error.retcode())),
                std::string::npos)
          << c.what << ": " << message;
    }
  }
}

TEST(DdsEntityTest, ACallOnADeletedParticipantNamesTheCall) {
  // Keeps Cyclone open: with no entity left it would answer that it is not initialised.
  const auto keeps_cyclone_open = create_participant(test_domain(), default_dds_config_path());
  auto participant = create_participant(test_domain(), default_dds_config_path());
  const auto handle = participant.get();
  participant.reset();
  try {
    check(dds_create_topic(handle, &aquapool_dds_Heartbeat_desc, "aquapool_heartbeat", nullptr, nullptr),
          "creating a topic", "dds_create_topic");
    ADD_FAILURE() << "Cyclone made a topic in a deleted participant";
  } catch (const DdsError& error) {
    EXPECT_EQ(error.call(), "dds_create_topic");
    EXPECT_EQ(error.code(), ErrorCode::Internal);
    EXPECT_EQ(error.retcode(), DDS_RETCODE_BAD_PARAMETER);
  }
}

TEST(DdsEntityTest, AConfigCycloneRejectsIsAnInvalidArgumentNamingTheFile) {
  const auto path =
      std::filesystem::temp_directory_path() / ("aquapool-bad-cyclone-" + std::to_string(getpid()) + ".xml");
  std::ofstream(path) << "<CycloneDDS><Domain><General><NoSuchSetting>1</NoSuchSetting></General></Domain>"
                         "</CycloneDDS>";
  try {
    create_participant(test_domain(100), path.string());
    ADD_FAILURE() << "Cyclone took a config with an unknown element";
  } catch (const DdsError& error) {
    EXPECT_EQ(error.call(), "dds_create_domain");
    EXPECT_EQ(error.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
  std::filesystem::remove(path);
}

TEST(DdsEntityTest, AnEntityIsDeletedWhenItsLastOwnerLetsGoAndNotBefore) {
  const auto participant = create_participant(test_domain(), default_dds_config_path());
  auto topic = heartbeat_topic(participant);
  const auto handle = topic.get();
  ASSERT_TRUE(alive(handle));

  auto moved = std::move(topic);
  EXPECT_FALSE(topic);
  EXPECT_EQ(topic.get(), 0);
  EXPECT_EQ(moved.get(), handle);
  topic.reset();  // owns nothing since the move: deletes nothing
  EXPECT_TRUE(alive(handle));

  auto other = heartbeat_topic(participant);
  const auto other_handle = other.get();
  other = std::move(moved);  // deletes what `other` owned, takes over the first topic
  EXPECT_FALSE(alive(other_handle));
  EXPECT_TRUE(alive(handle));

  other.reset();
  EXPECT_FALSE(alive(handle));
  other.reset();  // a second reset owns nothing
  EXPECT_FALSE(other);
}

TEST(DdsEntityTest, WhatWasMadeInAnEntityKeepsItAliveUntilItGoes) {
  auto participant = create_participant(test_domain(), default_dds_config_path());
  auto topic = heartbeat_topic(participant);
  auto reader = create_reader(topic, nullptr);
  const auto participant_handle = participant.get();
  const auto topic_handle = topic.get();

  participant.reset();
  topic.reset();
  // Cyclone deletes children with their parent: the reader's handle would be dead.
  EXPECT_TRUE(alive(participant_handle));
  EXPECT_TRUE(alive(topic_handle));
  EXPECT_TRUE(alive(reader.get()));

  reader.reset();
  EXPECT_FALSE(alive(topic_handle));
  EXPECT_FALSE(alive(participant_handle));
}

TEST(DdsEntityTest, ParticipantsShareTheirDomainAndTheLastOneOutDeletesIt) {
  auto first = create_participant(test_domain(), default_dds_config_path());
  auto second = create_participant(test_domain(), "/not/read/since/the/domain/is/open.xml");
  const auto domain = dds_get_parent(first.get());
  ASSERT_GT(domain, 0);
  EXPECT_EQ(dds_get_parent(second.get()), domain);

  first.reset();
  EXPECT_TRUE(alive(domain));
  second.reset();
  EXPECT_FALSE(alive(domain));

  // Opened afresh, from the config this time.
  const auto again = create_participant(test_domain(), default_dds_config_path());
  EXPECT_TRUE(alive(again.get()));
}

TEST(DdsEntityTest, AQosCopyIsDeepAndCarriesUserData) {
  Qos original;
  original.keep_last(4).user_data("credentials");
  const Qos copy(original);
  original.user_data("changed");
  EXPECT_EQ(user_data_of(*copy.get()), "credentials");
  EXPECT_EQ(user_data_of(*original.get()), "changed");
  EXPECT_EQ(user_data_of(*Qos().get()), std::nullopt);
}

}  // namespace
}  // namespace aquapool::client::dds
