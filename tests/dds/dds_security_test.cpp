// The DDS Security set of deploy/dds-security/ (docs/DDS.md, "What DDS Security would
// add"), with Cyclone's plugins from Debian: participants holding a certificate of
// the set's CA see each other's pools; one without security is not let in.
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "client/client.hpp"
#include "tests/dds/peer_process.hpp"

namespace aquapool::client {
namespace {

using namespace std::chrono_literals;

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
    const auto command = std::string(AQUAPOOL_SOURCE_DIR) + "/deploy/dds-security/make-identities.sh " +
                         dir_.string() + " writer:writer node:node > " + dir_.string() + ".log 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "see " << dir_.string() << ".log";
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    std::filesystem::remove(dir_.string() + ".log");
  }

  std::filesystem::path dir_;
};

TEST_F(DdsSecurityIntegrationTest, CertifiedParticipantsShareAPoolAndAnUncertifiedOneIsNotLetIn) {
  const auto secure_pool = "dds-secure." + std::to_string(getpid());
  const auto plain_pool = "dds-plain." + std::to_string(getpid());
  PeerProcess certified(AQUAPOOL_DDS_PEER, {"--pool", secure_pool, "--domain", std::to_string(secure_domain()),
                                            "--elements", "4", "--commits", "5", "--go-now", "--dds-config",
                                            (dir_ / "writer.xml").string()});
  ASSERT_EQ(certified.line(), "allocated");
  ASSERT_EQ(certified.line(), "wrote 5");
  PeerProcess uncertified(AQUAPOOL_DDS_PEER, {"--pool", plain_pool, "--domain", std::to_string(secure_domain()),
                                              "--elements", "4", "--commits", "5", "--go-now"});
  ASSERT_EQ(uncertified.line(), "allocated");
  ASSERT_EQ(uncertified.line(), "wrote 5");

  ClientOptions options;
  options.transport = "dds";
  options.dds_domain = secure_domain();
  options.dds_config = (dir_ / "node.xml").string();
  options.request_timeout = 5000ms;  // the security handshake comes first
  Client node(options);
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
  ClientOptions options;
  options.transport = "dds";
  options.dds_domain = secure_domain();
  options.dds_config = (dir_ / "node.xml").string();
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
