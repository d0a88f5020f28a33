#include "server/server_config.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace aquapool::server {
namespace {

using nlohmann::json;
constexpr std::uint32_t kMaxMessage = protocol::kDefaultMaxMessageSize;

std::string config_error(const std::string& text) {
  try {
    parse_config(json::parse(text), kMaxMessage);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ServerConfigTest, ParsesPoolsAndRoles) {
  const auto config = parse_config(json::parse(R"({
    "server_name": "cave",
    "pools": [
      {"name": "projectors", "kind": "projector", "element_count": 6},
      {"name": "scene", "kind": "data", "element_count": 32, "element_size": 128}
    ],
    "roles": {
      "node": {"read": ["*"]},
      "animator": {"read": ["*"], "write": ["scene"], "allocate": true}
    }
  })"),
                                   kMaxMessage);
  EXPECT_EQ(config.server_name, "cave");
  ASSERT_EQ(config.pools.size(), 2u);
  EXPECT_EQ(config.pools[0].kind, protocol::PoolKind::Projector);
  EXPECT_EQ(config.pools[0].element_size, 80u);  // resolved to the kind's size
  EXPECT_EQ(config.pools[1].element_size, 128u);
  ASSERT_TRUE(config.roles.has_value());
  EXPECT_EQ(config.roles->size(), 2u);
  EXPECT_TRUE(config.roles->at("animator").allocate);
  EXPECT_EQ(config.roles->at("animator").write, std::vector<std::string>{"scene"});
  EXPECT_TRUE(config.roles->at("node").write.empty());
}

TEST(ServerConfigTest, WithoutRolesTheDefaultsApply) {
  const auto config = parse_config(json::parse(R"({"pools": []})"), kMaxMessage);
  EXPECT_FALSE(config.roles.has_value());
  EXPECT_EQ(config.server_name, "aquapoold");
}

TEST(ServerConfigTest, ErrorsNameTheField) {
  const struct {
    const char* config;
    const char* error;
  } cases[] = {
      {R"({"pools": [{"name": "a", "kind": "data", "element_count": 1},
                     {"name": "b", "kind": "pipe", "element_count": 1},
                     {"name": "c", "kind": "projektor", "element_count": 1}]})",
       R"(pools[2].kind: "projektor" is not one of projector, pipe, sensor, data)"},
      {R"({"pools": [{"name": "a", "kind": "data"}]})", "pools[0].element_count: missing"},
      {R"({"pools": [{"name": "a", "kind": "data", "element_count": "4"}]})",
       R"(pools[0].element_count: expected an integer in 0..4294967295, got "4")"},
      {R"({"pools": [{"name": "a", "kind": "data", "element_count": 0}]})",
       "pools[0]: element count 0 is not in 1..1048576"},
      {R"({"pools": [{"name": "a", "kind": "data", "element_count": 4, "element_size": 6}]})",
       "pools[0]: data element size 6 is not a whole number of floats"},
      {R"({"pools": [{"name": "a", "kind": "data", "element_count": 4096, "element_size": 1024}]})",
       "pools[0]: pool of 4194304 bytes exceeds the limit of"},
      {R"({"pools": [{"name": "a", "kind": "data", "element_count": 1, "colour": 1}]})",
       "pools[0].colour: unknown field (expected one of name, kind, element_count, element_size)"},
      {R"({"pools": [{"name": "a", "kind": "data", "element_count": 1},
                     {"name": "a", "kind": "data", "element_count": 1}]})",
       R"(pools[1].name: "a" is declared twice)"},
      {R"({"pools": [{"name": "", "kind": "data", "element_count": 1}]})", R"(pools[0].name: "" must be 1..128)"},
      {R"({"polls": []})", "polls: unknown field (expected one of server_name, pools, roles)"},
      {R"({"pools": {}})", "pools: expected an array"},
      {R"({"roles": {"node": {"read": "*"}}})", R"(roles.node.read: expected an array of pool name patterns, got "*")"},
      {R"({"roles": {"node": {"allocate": "yes"}}})", R"(roles.node.allocate: expected true or false, got "yes")"},
      {R"({"roles": {"node": {"raed": ["*"]}}})", "roles.node.raed: unknown field (expected one of read, write, allocate)"},
      {R"([1, 2])", "(top level): expected an object"},
  };
  for (const auto& c : cases) {
    const std::string error = config_error(c.config);
    EXPECT_EQ(error.rfind(c.error, 0), 0u) << "got: " << error << "\nwanted: " << c.error;
  }
}

TEST(ServerConfigTest, PoolsMustFitTheMaxMessageSize) {
  // 8192 data elements of 4 bytes: 32 KiB as a snapshot, but an update with every
  // other element dirty needs 4096 ranges of 16 bytes.
  const auto text = R"({"pools": [{"name": "a", "kind": "data", "element_count": 8192, "element_size": 4}]})";
  EXPECT_NO_THROW(parse_config(json::parse(text), kMaxMessage));
  try {
    parse_config(json::parse(text), 64 * 1024);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the max message size of 65536"), std::string::npos) << e.what();
  }
}

// The example in docs/SERVER.md is a real config, so the documentation cannot go stale.
TEST(ServerConfigTest, TheDocumentedExampleParses) {
  std::ifstream in(std::string(AQUAPOOL_SOURCE_DIR) + "/docs/SERVER.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const auto begin = doc.find("```json\n");
  ASSERT_NE(begin, std::string::npos);
  const auto end = doc.find("```", begin + 8);
  const auto config = parse_config(json::parse(doc.substr(begin + 8, end - begin - 8)), kMaxMessage);
  EXPECT_EQ(config.pools.size(), 4u);
  EXPECT_EQ(config.roles->size(), 4u);
}

TEST(ServerConfigTest, LoadingNamesTheFile) {
  try {
    load_config("/nonexistent/aquapool.json", kMaxMessage);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/aquapool.json: cannot be opened");
  }
}

}  // namespace
}  // namespace aquapool::server
