#include "protocol/access_rights.hpp"

#include <gtest/gtest.h>

namespace aquapool::protocol {
namespace {

TEST(AccessRightsTest, PatternsMatchExactNamesPrefixesAndEverything) {
  const struct {
    const char* pattern;
    const char* pool;
    bool matches;
  } cases[] = {
      {"scene", "scene", true},
      {"scene", "scenes", false},
      {"scene", "scen", false},
      {"sensors.*", "sensors.head", true},
      {"sensors.*", "sensors.", true},
      {"sensors.*", "sensors", false},
      {"sensors.*", "projectors", false},
      {"*", "anything", true},
      {"*", "", true},
      {"", "scene", false},
      {"a*", "b", false},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(pattern_matches(c.pattern, c.pool), c.matches) << c.pattern << " vs " << c.pool;
  }
}

TEST(AccessRightsTest, DefaultRolesReadEverythingAndOnlyWritersWrite) {
  const auto rights = AccessRights::defaults();
  const RoleRights* node = rights.find("node");
  ASSERT_NE(node, nullptr);
  EXPECT_TRUE(node->can_read("any.pool"));
  EXPECT_FALSE(node->can_write("any.pool"));
  EXPECT_FALSE(node->can_allocate("any.pool"));
  // Its own status pool is the one a node writes, and creates when first there.
  EXPECT_TRUE(node->can_write("node-status"));
  EXPECT_TRUE(node->can_allocate("node-status"));
  EXPECT_TRUE(node->can_write("node-grid"));
  // And the checkpoints of a stateful scene, which one node of a room writes.
  EXPECT_TRUE(node->can_allocate("checkpoint.snow"));
  EXPECT_FALSE(node->can_write("checkpoints"));
  EXPECT_FALSE(node->allocate);
  for (const char* role : {"writer", "admin"}) {
    const RoleRights* r = rights.find(role);
    ASSERT_NE(r, nullptr) << role;
    EXPECT_TRUE(r->can_read("x"));
    EXPECT_TRUE(r->can_write("x"));
    EXPECT_TRUE(r->allocate);
  }
  EXPECT_EQ(rights.find("pilot"), nullptr);
}

TEST(AccessRightsTest, ARoleMayWriteOnlyWhatItsPatternsName) {
  const AccessRights rights({{"tracker", RoleRights{{"*"}, {"sensors.*", "clock"}, false}}});
  const RoleRights* tracker = rights.find("tracker");
  ASSERT_NE(tracker, nullptr);
  EXPECT_TRUE(tracker->can_write("sensors.wand"));
  EXPECT_TRUE(tracker->can_write("clock"));
  EXPECT_FALSE(tracker->can_write("scene"));
  EXPECT_TRUE(tracker->can_read("scene"));
  EXPECT_EQ(rights.find("node"), nullptr);  // a config's roles replace the defaults
}

}  // namespace
}  // namespace aquapool::protocol
