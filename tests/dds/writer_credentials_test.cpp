// The credentials a DDS writer carries in USER_DATA (client/dds/writer_credentials.hpp).
#include "client/dds/writer_credentials.hpp"

#include <gtest/gtest.h>

namespace aquapool::client::dds {
namespace {

ParticipantGuid guid(std::uint8_t seed) {
  ParticipantGuid out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<std::uint8_t>(seed + i);
  return out;
}

TEST(WriterCredentialsTest, TheSameTokenProvesNameAndRole) {
  const auto data = writer_credentials("s3cret", guid(1), "animator", "writer");
  const auto identity = check_writer_credentials("s3cret", guid(1), data);
  EXPECT_TRUE(identity.proven) << identity.problem;
  EXPECT_EQ(identity.client_name, "animator");
  EXPECT_EQ(identity.role, "writer");
}

TEST(WriterCredentialsTest, NoTokenOnEitherSideMatchesAsOnTcp) {
  EXPECT_TRUE(check_writer_credentials("", guid(1), writer_credentials("", guid(1), "n", "node")).proven);
}

TEST(WriterCredentialsTest, RefusalsSayWhy) {
  const auto good = writer_credentials("s3cret", guid(1), "animator", "writer");
  std::string claimed_admin = good;
  claimed_admin.replace(claimed_admin.find("writer"), 6, "admin!");
  const struct {
    const char* what;
    std::string token;
    ParticipantGuid participant;
    std::string data;
    const char* problem;
  } cases[] = {
      {"another token", "guess", guid(1), good, "does not match"},
      {"copied onto another participant", "s3cret", guid(2), good, "does not match"},
      {"role changed after signing", "s3cret", guid(1), claimed_admin, "does not match"},
      {"no user data", "s3cret", guid(1), "", "no aquapool credentials"},
      {"another header", "s3cret", guid(1), "hello\na\nb\nc", "malformed"},
      {"short proof", "s3cret", guid(1), "aquapool-credentials 1\na\nwriter\nabcd", "malformed"},
      {"not hex", "s3cret", guid(1), "aquapool-credentials 1\na\nwriter\n" + std::string(64, 'z'), "malformed"},
      {"name with a newline", "s3cret", guid(1), writer_credentials("s3cret", guid(1), "a\nb", "writer"), "malformed"},
  };
  for (const auto& c : cases) {
    const auto identity = check_writer_credentials(c.token, c.participant, c.data);
    EXPECT_FALSE(identity.proven) << c.what;
    EXPECT_NE(identity.problem.find(c.problem), std::string::npos) << c.what << ": " << identity.problem;
  }
}

TEST(WriterCredentialsTest, GuidsPrintAsHex) {
  EXPECT_EQ(guid_hex(guid(0)), "000102030405060708090a0b0c0d0e0f");
}

}  // namespace
}  // namespace aquapool::client::dds
