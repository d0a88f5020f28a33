// The registry's side of durability: what it asks the CommitLog, and how restore and
// replay refuse state that does not fit.

#include <gtest/gtest.h>

#include <stdexcept>

#include "server/pool_registry.hpp"

namespace aquapool::server {
namespace {

using protocol::ErrorCode;

class RecordingLog : public CommitLog {
 public:
  std::optional<protocol::Error> pool_created(const protocol::PoolInfo& info, std::string_view owner) override {
    created.push_back(info.name + "/" + std::string(owner));
    return fail;
  }
  std::optional<protocol::Error> committed(const protocol::WriteBatch&, std::uint64_t version, std::int64_t) override {
    versions.push_back(version);
    return fail;
  }
  std::vector<std::string> created;
  std::vector<std::uint64_t> versions;
  std::optional<protocol::Error> fail;
};

protocol::WriteBatch batch(std::uint32_t pool_id, std::uint32_t index, std::byte value) {
  return {pool_id, 0, {{index, 1, protocol::Bytes(8, value)}}};
}

pools::PoolState state(std::uint32_t id, const char* name, std::uint64_t version) {
  protocol::PoolInfo info{.pool_id = id, .name = name, .kind = protocol::PoolKind::Data, .element_size = 8,
                          .element_count = 2, .version = version};
  return {info, "owner", 10, 20, protocol::Bytes(16, std::byte{5}), {version, 0}};
}

TEST(PoolRegistryRestoreTest, TheLogHearsOfEachChangeBeforeItTakesEffect) {
  PoolRegistry registry(protocol::kDefaultMaxMessageSize);
  RecordingLog log;
  registry.set_log(&log);
  ASSERT_TRUE(std::holds_alternative<protocol::PoolInfo>(registry.allocate({"p", protocol::PoolKind::Data, 2, 8}, "alice")));
  ASSERT_TRUE(std::holds_alternative<protocol::WriteAck>(registry.commit(batch(1, 0, std::byte{1}), 5)));
  EXPECT_EQ(log.created, std::vector<std::string>{"p/alice"});
  EXPECT_EQ(log.versions, std::vector<std::uint64_t>{1});
  EXPECT_EQ(registry.owned_by("alice"), 1u);

  // A failing log stops the change: no version, no pool, the log's error as the reply.
  log.fail = protocol::Error{ErrorCode::Internal, "not recorded: disk full"};
  const auto refused = registry.commit(batch(1, 0, std::byte{2}), 6);
  ASSERT_TRUE(std::holds_alternative<protocol::Error>(refused));
  EXPECT_EQ(std::get<protocol::Error>(refused).message, "not recorded: disk full");
  EXPECT_EQ(registry.find(1)->version(), 1u);
  EXPECT_TRUE(std::holds_alternative<protocol::Error>(registry.allocate({"q", protocol::PoolKind::Data, 1, 8}, "alice")));
  EXPECT_EQ(registry.find("q"), nullptr);
}

TEST(PoolRegistryRestoreTest, ReplaySkipsWhatTheSnapshotHoldsAndAppliesTheRest) {
  PoolRegistry registry(protocol::kDefaultMaxMessageSize);
  registry.restore(state(1, "p", 3));
  registry.replay(pools::PoolCreated{state(1, "p", 0).info, "owner"});  // already there
  registry.replay(pools::CommitRecord{1, 2, 0, 0, {{0, 1, protocol::Bytes(8, std::byte{9})}}});  // older: skipped
  registry.replay(pools::CommitRecord{1, 4, 44, 0, {{1, 1, protocol::Bytes(8, std::byte{7})}}});
  const pools::Pool& pool = *registry.find(1);
  EXPECT_EQ(pool.version(), 4u);
  EXPECT_EQ(pool.element(0)[0], std::byte{5});
  EXPECT_EQ(pool.element(1)[0], std::byte{7});
  EXPECT_EQ(pool.element_version(1), 4u);
  EXPECT_EQ(pool.commit_time_ns(), 44);
  EXPECT_EQ(registry.owned_by("owner"), 1u);
}

TEST(PoolRegistryRestoreTest, StateThatDoesNotFitIsRefusedNamingWhy) {
  const auto refuses = [](auto&& restore_into, const std::string& expected) {
    PoolRegistry registry(protocol::kDefaultMaxMessageSize);
    try {
      restore_into(registry);
      ADD_FAILURE() << "accepted; expected: " << expected;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refuses([](PoolRegistry& r) { r.restore(state(2, "p", 1)); }, "out of order: the next pool id is 1");
  refuses([](PoolRegistry& r) {
    auto s = state(1, "p", 1);
    s.data.pop_back();
    r.restore(s);
  }, "15 bytes and 2 element versions");
  refuses([](PoolRegistry& r) {
    auto s = state(1, "p", 1);
    s.element_versions[1] = 9;
    r.restore(s);
  }, "newer than the pool's 1");
  refuses([](PoolRegistry& r) {
    auto s = state(1, "p", 1);
    s.info.element_count = 0;
    r.restore(s);
  }, "element count 0");
  refuses([](PoolRegistry& r) {
    r.restore(state(1, "p", 1));
    r.replay(pools::CommitRecord{1, 3, 0, 0, {{0, 1, protocol::Bytes(8)}}});
  }, "follows version 1: versions are missing");
  refuses([](PoolRegistry& r) { r.replay(pools::CommitRecord{7, 1, 0, 0, {}}); }, "pool id 7, which does not exist");
  refuses([](PoolRegistry& r) {
    r.restore(state(1, "p", 1));
    r.replay(pools::CommitRecord{1, 2, 0, 0, {{5, 1, protocol::Bytes(8)}}});
  }, "outside pool 'p'");
}

}  // namespace
}  // namespace aquapool::server
