// The DDS Security set of deploy/dds-security/ (docs/DDS.md, "What DDS Security would
// add"), with Cyclone's plugins from Debian: participants holding a certificate of
// the set's CA see each other's pools; one without security is not let in.
#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "client/client.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/process.hpp"

namespace aquapool::client {
namespace {

// Its own domain: a process has one configuration per domain, and the other tests'
// is the plain one.
std::uint32_t secure_domain() { return 201 + static_cast<std::uint32_t>(getpid()) % 29; }

class DdsSecurityIntegrationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists("/usr/lib/x86_64-linux-gnu/libddsc0debian/libdds_security_auth.so")) {
      GTEST_SKIP() << "Cyclone's DDS Security plugins (libddsc0debian) are not installed";
    }
    dir_ = std::filesystem::temp_directory_path() / ("aquapool-dds-security." + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    const auto made = test::run({std::string(AQUAPOOL_SOURCE_DIR) + "/deploy/dds-security/make-identities.sh",
                                 dir_.string(), "writer:writer", "node:node"});
    ASSERT_EQ(made.exit_code, 0) << made.output;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A writer peer (dds_peer_main.cpp) in the secure domain.
  static test::ProcessOptions peer(std::vector<std::string> args) {
    args.insert(args.begin(), {AQUAPOOL_DDS_PEER, "--domain", std::to_string(secure_domain()), "--elements", "4",
                               "--commits", "5", "--go-now"});
    return {.argv = args, .split_stderr = true, .stdin_pipe = true};
  }
  // A node of the secure domain with the given identity.
  ClientOptions node_options(const std::string& identity) const {
    auto options = test::dds_client_options("node");
    options.dds_domain = secure_domain();
    options.dds_config = (dir_ / (identity + ".xml")).string();
    return options;
  }

  std::filesystem::path dir_;
};

TEST_F(DdsSecurityIntegrationTest, CertifiedParticipantsShareAPoolAndAnUncertifiedOneIsNotLetIn) {
  const auto secure_pool = "dds-secure." + std::to_string(getpid());
  const auto plain_pool = "dds-plain." + std::to_string(getpid());
  test::Process certified(peer({"--pool", secure_pool, "--dds-config", (dir_ / "writer.xml").string()}));
  ASSERT_EQ(certified.next_line(), "allocated");
  ASSERT_EQ(certified.next_line(), "wrote 5");
  test::Process uncertified(peer({"--pool", plain_pool}));
  ASSERT_EQ(uncertified.next_line(), "allocated");
  ASSERT_EQ(uncertified.next_line(), "wrote 5");

  Client node(node_options("node"));  // its request timeout covers the security handshake, which comes first
  const auto handle = node.attach(secure_pool);
  EXPECT_EQ(handle.info_at_attach().version, 5u);
  try {
    node.attach(plain_pool);
    FAIL() << "a pool of a participant without a certificate was visible";
  } catch (const protocol::ProtocolError& error) {
    EXPECT_EQ(error.code(), protocol::ErrorCode::UnknownPool);
  }
}

TEST_F(DdsSecurityIntegrationTest, ANodeIdentityMayNotPublishAPoolWhateverRoleItClaims) {
  // The token check would let a process claiming role "writer" allocate; the node
  // certificate's permissions do not let it open the pool writers.
  auto options = node_options("node");
  options.role = "writer";
  Client impostor(options);
  try {
    impostor.allocate("dds-secure-impostor." + std::to_string(getpid()), protocol::PoolKind::Data, 2, 4);
    FAIL() << "a node identity published a pool";
  } catch (const protocol::ProtocolError& error) {
    EXPECT_EQ(error.code(), protocol::ErrorCode::PermissionDenied);
    EXPECT_NE(std::string(error.what()).find("aquapool_pool_shape"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace aquapool::client
