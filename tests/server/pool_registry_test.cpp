#include "server/pool_registry.hpp"

#include <gtest/gtest.h>

#include "protocol/codec.hpp"

namespace aquapool::server {
namespace {

using protocol::ErrorCode;

class RecordingSubscriber : public Subscriber {
 public:
  void on_commit(CommitUpdate& update) override { frames.push_back(update.frame()); }
  std::vector<SharedBytes> frames;
};

protocol::PoolInfo allocated(PoolRegistry& registry, const protocol::Allocate& request) {
  auto result = registry.allocate(request);
  if (auto* error = std::get_if<protocol::Error>(&result)) ADD_FAILURE() << error->message;
  return std::get<protocol::PoolInfo>(result);
}

// Commits and publishes to everyone, as a session does for a writer that is not subscribed.
Result<protocol::WriteAck> commit_and_publish(PoolRegistry& registry, const protocol::WriteBatch& batch,
                                              std::int64_t commit_time_ns) {
  auto result = registry.commit(batch, commit_time_ns);
  if (std::holds_alternative<protocol::WriteAck>(result)) {
    CommitUpdate update(*registry.find(batch.pool_id), batch.ranges);
    registry.publish(update);
  }
  return result;
}

ErrorCode error_of(const Result<protocol::PoolInfo>& result) {
  return std::holds_alternative<protocol::Error>(result) ? std::get<protocol::Error>(result).code : ErrorCode::Internal;
}

protocol::ElementRange range(std::uint32_t first, std::uint32_t count, std::uint32_t size, std::byte value) {
  return {first, count, protocol::Bytes(std::size_t{count} * size, value)};
}

TEST(PoolRegistryTest, AllocatingTheSameShapeAgainReturnsThePool) {
  PoolRegistry registry(protocol::kDefaultMaxMessageSize);
  const auto first = allocated(registry, {"scene", protocol::PoolKind::Data, 8, 0});
  EXPECT_EQ(first.pool_id, 1u);
  EXPECT_EQ(first.element_size, 64u);
  const auto again = allocated(registry, {"scene", protocol::PoolKind::Data, 8, 64});
  EXPECT_EQ(again.pool_id, first.pool_id);
  EXPECT_EQ(error_of(registry.allocate({"scene", protocol::PoolKind::Data, 9, 0})), ErrorCode::PoolExists);
  EXPECT_EQ(error_of(registry.allocate({"scene", protocol::PoolKind::Sensor, 8, 0})), ErrorCode::PoolExists);
  EXPECT_EQ(allocated(registry, {"heads", protocol::PoolKind::Sensor, 2, 0}).pool_id, 2u);
}

TEST(PoolRegistryTest, RefusesBadShapes) {
  PoolRegistry registry(64 * 1024);
  EXPECT_EQ(error_of(registry.allocate({"", protocol::PoolKind::Data, 1, 0})), ErrorCode::InvalidArgument);
  EXPECT_EQ(error_of(registry.allocate({"a", protocol::PoolKind::Pipe, 1, 12})), ErrorCode::WrongElementSize);
  EXPECT_EQ(error_of(registry.allocate({"a", protocol::PoolKind::Data, 2000, 64})), ErrorCode::LimitExceeded);
  EXPECT_EQ(registry.list().size(), 0u);
}

TEST(PoolRegistryTest, CommitFansOutOneSharedEncodingToSubscribersOfThatPoolOnly) {
  PoolRegistry registry(protocol::kDefaultMaxMessageSize);
  const auto a = allocated(registry, {"a", protocol::PoolKind::Data, 16, 8});
  const auto b = allocated(registry, {"b", protocol::PoolKind::Data, 16, 8});
  RecordingSubscriber s1, s2, other;
  registry.subscribe(a.pool_id, s1);
  registry.subscribe(a.pool_id, s2);
  registry.subscribe(a.pool_id, s2);  // twice is once
  registry.subscribe(b.pool_id, other);
  EXPECT_EQ(registry.subscriber_count(a.pool_id), 2u);

  auto result = commit_and_publish(registry, {a.pool_id, 0, {range(3, 2, 8, std::byte{7})}}, 1234);
  ASSERT_TRUE(std::holds_alternative<protocol::WriteAck>(result));
  EXPECT_EQ(std::get<protocol::WriteAck>(result).version, 1u);
  ASSERT_EQ(s1.frames.size(), 1u);
  ASSERT_EQ(s2.frames.size(), 1u);
  EXPECT_EQ(s1.frames[0].get(), s2.frames[0].get());  // one buffer, not two copies
  EXPECT_TRUE(other.frames.empty());

  const auto decoded = protocol::decode_exact(*s1.frames[0]);
  ASSERT_EQ(decoded.status, protocol::DecodeStatus::Good);
  const auto& update = std::get<protocol::Update>(decoded.envelope.message);
  EXPECT_EQ(decoded.envelope.request_id, 0u);
  EXPECT_EQ(update.version, 1u);
  EXPECT_EQ(update.commit_time_ns, 1234);
  EXPECT_EQ(update.commits, 1u);
  ASSERT_EQ(update.ranges.size(), 1u);  // only the changed elements
  EXPECT_EQ(update.ranges[0].first, 3u);
  EXPECT_EQ(update.ranges[0].count, 2u);
}

// The session acknowledges between commit and publish: committing tells nobody,
// and the writer, which served itself first, is skipped by publish.
TEST(PoolRegistryTest, CommitTellsNobodyAndPublishSkipsTheWriter) {
  PoolRegistry registry(protocol::kDefaultMaxMessageSize);
  const auto a = allocated(registry, {"a", protocol::PoolKind::Data, 4, 4});
  RecordingSubscriber writer, other;
  registry.subscribe(a.pool_id, writer);
  registry.subscribe(a.pool_id, other);
  const protocol::WriteBatch batch{a.pool_id, 0, {range(1, 1, 4, std::byte{3})}};
  ASSERT_TRUE(std::holds_alternative<protocol::WriteAck>(registry.commit(batch, 1)));
  EXPECT_EQ(registry.find(a.pool_id)->version(), 1u);
  EXPECT_TRUE(writer.frames.empty());
  EXPECT_TRUE(other.frames.empty());

  CommitUpdate update(*registry.find(a.pool_id), batch.ranges);
  registry.publish(update, &writer);
  EXPECT_TRUE(writer.frames.empty());
  ASSERT_EQ(other.frames.size(), 1u);
  EXPECT_EQ(std::get<protocol::Update>(protocol::decode_exact(*other.frames[0]).envelope.message).version, 1u);
}

TEST(PoolRegistryTest, OverlappingRangesTravelOnceWithTheFinalValues) {
  PoolRegistry registry(protocol::kDefaultMaxMessageSize);
  const auto a = allocated(registry, {"a", protocol::PoolKind::Data, 8, 4});
  RecordingSubscriber s;
  registry.subscribe(a.pool_id, s);
  commit_and_publish(registry, {a.pool_id, 0, {range(0, 3, 4, std::byte{1}), range(2, 2, 4, std::byte{2})}}, 1);
  ASSERT_EQ(s.frames.size(), 1u);
  const auto update = std::get<protocol::Update>(protocol::decode_exact(*s.frames[0]).envelope.message);
  ASSERT_EQ(update.ranges.size(), 1u);
  EXPECT_EQ(update.ranges[0].first, 0u);
  EXPECT_EQ(update.ranges[0].count, 4u);
  EXPECT_EQ(update.ranges[0].bytes[8], std::byte{2});  // element 2 as written last
}

TEST(PoolRegistryTest, AnInvalidBatchChangesNothingAndNotifiesNobody) {
  PoolRegistry registry(protocol::kDefaultMaxMessageSize);
  const auto a = allocated(registry, {"a", protocol::PoolKind::Data, 4, 4});
  RecordingSubscriber s;
  registry.subscribe(a.pool_id, s);
  auto result = registry.commit({a.pool_id, 0, {range(0, 1, 4, std::byte{1}), range(3, 2, 4, std::byte{1})}}, 1);
  ASSERT_TRUE(std::holds_alternative<protocol::Error>(result));
  EXPECT_EQ(std::get<protocol::Error>(result).code, ErrorCode::IndexOutOfRange);
  EXPECT_EQ(registry.find(a.pool_id)->version(), 0u);
  EXPECT_TRUE(s.frames.empty());
  auto unknown = registry.commit({99, 0, {range(0, 1, 4, std::byte{1})}}, 1);
  EXPECT_EQ(std::get<protocol::Error>(unknown).code, ErrorCode::UnknownPool);
}

TEST(PoolRegistryTest, UnsubscribedSubscribersHearNothing) {
  PoolRegistry registry(protocol::kDefaultMaxMessageSize);
  const auto a = allocated(registry, {"a", protocol::PoolKind::Data, 4, 4});
  RecordingSubscriber s;
  registry.subscribe(a.pool_id, s);
  registry.unsubscribe_all(s);
  commit_and_publish(registry, {a.pool_id, 0, {range(0, 1, 4, std::byte{1})}}, 1);
  EXPECT_TRUE(s.frames.empty());
}

}  // namespace
}  // namespace aquapool::server
