// The TCP transport's pools across reconnects, without a socket: what is sent after
// each (re)connect, which handler each reply raises, when the connection is ready,
// and how failed pools are retried.

#include "client/tcp/resync.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace aquapool::client::tcp {
namespace {

using namespace std::chrono_literals;
using protocol::ErrorCode;
using protocol::ErrorMessage;
using protocol::Message;
using protocol::ResumeMode;

constexpr std::uint32_t kElementSize = 4;
constexpr std::uint32_t kElements = 3;

protocol::PoolInfo info(const std::string& name, std::uint32_t pool_id) {
  return {pool_id, name, protocol::PoolKind::Data, kElementSize, kElements, 0};
}

protocol::Update update_of(std::uint32_t pool_id, std::uint64_t version, std::uint32_t commits,
                           std::vector<protocol::ElementRange> ranges) {
  return {pool_id, version, 1000, 0, commits, std::move(ranges)};
}

// Every element, each byte set to `fill`.
protocol::Update full(std::uint32_t pool_id, std::uint64_t version, std::uint8_t fill) {
  return update_of(pool_id, version, 0,
                   {{0, kElements, protocol::Bytes(kElements * kElementSize, std::byte{fill})}});
}

protocol::Resumed resumed(ResumeMode mode, std::uint64_t history_id, std::uint64_t held, protocol::Update update) {
  return {mode, history_id, held, std::move(update)};
}

// The requests of a step by pool name (the machine sends at most one per pool).
std::map<std::string, Message> by_pool(const Steps& steps) {
  std::map<std::string, Message> sent;
  for (const auto& r : steps.send) EXPECT_TRUE(sent.emplace(r.pool, r.request).second) << "two requests for " << r.pool;
  return sent;
}

bool has_warning(const Steps& steps, const std::string& text) {
  return std::any_of(steps.notes.begin(), steps.notes.end(), [&](const ResyncNote& n) {
    return n.level == ResyncNote::Level::Warning && n.text.find(text) != std::string::npos;
  });
}

class ResyncTest : public ::testing::Test {
 protected:
  Resync resync{100ms, 2000ms};

  // A pool attached and subscribed on the first connection, at `version` of server run `history_id`.
  void subscribe(const std::string& name, std::uint32_t pool_id, std::uint64_t history_id, std::uint64_t version) {
    resync.attached(info(name, pool_id), std::nullopt);
    resync.subscribed(name, {}, resumed(ResumeMode::FullSnapshot, history_id, 0, full(pool_id, version, 1)));
  }

  // Connects with every pool attached again under id `new_id`; returns the Resume each
  // subscribed pool sends.
  std::map<std::string, protocol::Resume> reconnect(const std::map<std::string, std::uint32_t>& new_ids) {
    resync.closed();
    const auto sent = by_pool(resync.connected());
    std::map<std::string, protocol::Resume> resumes;
    for (const auto& [name, id] : new_ids) {
      EXPECT_TRUE(sent.contains(name)) << name << " not attached again";
      for (const auto& r : resync.attach_reply(name, info(name, id)).send) {
        resumes[name] = std::get<protocol::Resume>(r.request);
      }
    }
    return resumes;
  }
};

TEST_F(ResyncTest, AConnectionWithoutPoolsIsReadyAtOnce) {
  const auto steps = resync.connected();
  EXPECT_TRUE(steps.send.empty());
  EXPECT_TRUE(steps.ready);
  EXPECT_FALSE(steps.retry_after);
}

TEST_F(ResyncTest, TheFirstSubscribeDeliversItsSnapshotAndPushesCountFromThere) {
  resync.connected();
  resync.attached(info("scene", 4), std::nullopt);
  EXPECT_EQ(resync.pool_id("scene"), 4u);
  EXPECT_FALSE(resync.pool_id("other")) << "a pool never attached has an id";

  std::vector<std::string> calls;
  SubscriptionHandlers handlers{
      [&](const protocol::Snapshot& s, bool after) {
        calls.push_back("snapshot v" + std::to_string(s.pool.version) + (after ? " after reconnect" : ""));
      },
      [&](const protocol::Update& u) { calls.push_back("update v" + std::to_string(u.version)); }};
  const auto delivery = resync.subscribed("scene", handlers, resumed(ResumeMode::FullSnapshot, 77, 0, full(4, 6, 9)));
  const auto& snapshot = std::get<SnapshotDelivery>(delivery.data);
  EXPECT_FALSE(snapshot.after_reconnect);
  EXPECT_EQ(snapshot.snapshot.pool.name, "scene");
  EXPECT_EQ(snapshot.snapshot.pool.version, 6u);
  EXPECT_EQ(snapshot.snapshot.data, protocol::Bytes(kElements * kElementSize, std::byte{9}));
  delivery.raise();

  const auto handlers_of_push = resync.pushed(update_of(4, 7, 1, {}));
  ASSERT_TRUE(handlers_of_push);
  handlers_of_push->on_update(update_of(4, 7, 1, {}));
  EXPECT_FALSE(resync.pushed(update_of(5, 7, 1, {}))) << "a push for another pool id found a subscription";
  EXPECT_EQ(calls, (std::vector<std::string>{"snapshot v6", "update v7"}));
}

TEST_F(ResyncTest, AReconnectAttachesEveryPoolByNameAndAllocatesTheAllocatedOnes) {
  resync.connected();
  const protocol::Allocate allocate{"mine", protocol::PoolKind::Data, kElements, kElementSize};
  resync.attached(info("mine", 1), allocate);
  resync.attached(info("theirs", 2), std::nullopt);
  resync.closed();
  EXPECT_FALSE(resync.pool_id("mine")) << "a pool has an id while no connection is up";

  const auto steps = resync.connected();
  const auto sent = by_pool(steps);
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(std::get<protocol::Allocate>(sent.at("mine")), allocate);
  EXPECT_EQ(std::get<protocol::Attach>(sent.at("theirs")).name, "theirs");
  EXPECT_FALSE(steps.ready) << "ready before the pools were attached";

  EXPECT_FALSE(resync.attach_reply("theirs", info("theirs", 12)).ready);
  EXPECT_TRUE(resync.attach_reply("mine", info("mine", 11)).ready);
  EXPECT_EQ(resync.pool_id("mine"), 11u) << "the new server's id";
  EXPECT_EQ(resync.pool_id("theirs"), 12u);
}

TEST_F(ResyncTest, AResumeSendsTheHeldVersionAndItsChangesRaiseOnUpdate) {
  resync.connected();
  subscribe("scene", 4, 77, 6);
  resync.pushed(update_of(4, 9, 3, {}));  // the newest version held

  const auto resumes = reconnect({{"scene", 14}});
  ASSERT_TRUE(resumes.contains("scene"));
  EXPECT_EQ(resumes.at("scene"), (protocol::Resume{14, 77, 9}));

  const auto changes = update_of(14, 12, 3, {{1, 1, protocol::Bytes(kElementSize, std::byte{5})}});
  const auto steps = resync.resume_reply("scene", resumed(ResumeMode::Changes, 77, 9, changes));
  EXPECT_TRUE(steps.ready);
  ASSERT_EQ(steps.deliver.size(), 1u);
  EXPECT_EQ(std::get<protocol::Update>(steps.deliver[0].data), changes);
  EXPECT_TRUE(resync.pushed(update_of(14, 13, 1, {}))) << "pushes under the new id do not reach the subscription";
  EXPECT_FALSE(resync.pushed(update_of(4, 13, 1, {}))) << "pushes under the old id still reach it";

  // The next reconnect resumes from what the changes and the push brought.
  EXPECT_EQ(reconnect({{"scene", 15}}).at("scene"), (protocol::Resume{15, 77, 13}));
}

TEST_F(ResyncTest, AResumeTheServerHasNoHistoryForRaisesOnSnapshotAfterReconnect) {
  resync.connected();
  subscribe("scene", 4, 77, 6);
  reconnect({{"scene", 4}});

  // Another server run: a full snapshot at a lower version, taken as it is.
  const auto steps = resync.resume_reply("scene", resumed(ResumeMode::FullSnapshot, 88, 6, full(4, 2, 3)));
  EXPECT_TRUE(steps.ready);
  ASSERT_EQ(steps.deliver.size(), 1u);
  const auto& snapshot = std::get<SnapshotDelivery>(steps.deliver[0].data);
  EXPECT_TRUE(snapshot.after_reconnect);
  EXPECT_EQ(snapshot.snapshot.pool.version, 2u);
  EXPECT_EQ(snapshot.snapshot.data, protocol::Bytes(kElements * kElementSize, std::byte{3}));

  EXPECT_EQ(reconnect({{"scene", 4}}).at("scene"), (protocol::Resume{4, 88, 2})) << "the new run's history id";
}

TEST_F(ResyncTest, APoolThatCannotBeBroughtBackIsRetriedWhileTheRestIsReady) {
  resync.connected();
  subscribe("scene", 1, 77, 6);
  resync.attached(info("gone", 2), std::nullopt);
  resync.closed();
  resync.connected();

  const auto failed = resync.attach_reply("gone", ErrorMessage{ErrorCode::UnknownPool, "no pool 'gone'"});
  EXPECT_FALSE(failed.ready) << "ready while 'scene' is still being attached";
  EXPECT_TRUE(has_warning(failed, "pool 'gone' could not be re-attached: unknown_pool: no pool 'gone'"));
  resync.attach_reply("scene", info("scene", 1));
  const auto steps = resync.resume_reply("scene", resumed(ResumeMode::Changes, 77, 6, update_of(1, 6, 0, {})));
  EXPECT_TRUE(steps.ready);
  EXPECT_EQ(steps.retry_after, 100ms);
  EXPECT_FALSE(resync.pool_id("gone"));

  const auto retried = by_pool(resync.retry());
  ASSERT_EQ(retried.size(), 1u) << "retried more than the missing pool";
  EXPECT_EQ(std::get<protocol::Attach>(retried.at("gone")).name, "gone");
  const auto back = resync.attach_reply("gone", info("gone", 3));
  EXPECT_FALSE(back.ready) << "ready reported twice on one connection";
  EXPECT_FALSE(back.retry_after);
  EXPECT_EQ(resync.pool_id("gone"), 3u);
}

TEST_F(ResyncTest, ARefusedResumeRetriesTheWholePool) {
  resync.connected();
  subscribe("scene", 1, 77, 6);
  reconnect({{"scene", 1}});

  const auto steps = resync.resume_reply("scene", ErrorMessage{ErrorCode::PermissionDenied, "may not read 'scene'"});
  EXPECT_TRUE(steps.deliver.empty());
  EXPECT_TRUE(has_warning(steps, "could not resubscribe to 'scene': permission_denied"));
  EXPECT_TRUE(steps.ready);
  EXPECT_EQ(steps.retry_after, 100ms);
  EXPECT_FALSE(resync.pushed(update_of(1, 7, 1, {}))) << "a refused subscription gets pushes";

  const auto retried = by_pool(resync.retry());
  EXPECT_TRUE(std::holds_alternative<protocol::Attach>(retried.at("scene")));
  EXPECT_EQ(by_pool(resync.attach_reply("scene", info("scene", 1))).size(), 1u) << "no Resume after the re-attach";
}

TEST_F(ResyncTest, TheRetryDelayDoublesToItsLimitAndStartsOverOnTheNextConnection) {
  resync.connected();
  resync.attached(info("gone", 2), std::nullopt);
  resync.closed();
  resync.connected();
  const ErrorMessage missing{ErrorCode::UnknownPool, "no pool 'gone'"};
  const std::chrono::milliseconds expected[] = {100ms, 200ms, 400ms, 800ms, 1600ms, 2000ms, 2000ms};
  for (const auto delay : expected) {
    EXPECT_EQ(resync.attach_reply("gone", missing).retry_after, delay);
    ASSERT_EQ(resync.retry().send.size(), 1u);
  }
  resync.closed();
  resync.connected();
  EXPECT_EQ(resync.attach_reply("gone", missing).retry_after, 100ms);
}

TEST_F(ResyncTest, RepliesOfAConnectionThatClosedMidResyncAreIgnored) {
  resync.connected();
  subscribe("scene", 1, 77, 6);
  resync.closed();
  ASSERT_EQ(resync.connected().send.size(), 1u);
  resync.closed();

  // What the closed connection still delivers (its requests fail when it closes).
  const ErrorMessage lost{ErrorCode::ConnectionClosed, "connection lost before the reply"};
  const struct {
    const char* what;
    Steps steps;
  } late[] = {
      {"attach reply", resync.attach_reply("scene", info("scene", 1))},
      {"attach failure", resync.attach_reply("scene", lost)},
      {"resume reply", resync.resume_reply("scene", resumed(ResumeMode::Changes, 77, 6, update_of(1, 7, 1, {})))},
      {"retry", resync.retry()},
  };
  for (const auto& l : late) {
    EXPECT_TRUE(l.steps.send.empty()) << l.what;
    EXPECT_TRUE(l.steps.deliver.empty()) << l.what;
    EXPECT_FALSE(l.steps.ready) << l.what;
    EXPECT_FALSE(l.steps.retry_after) << l.what;
  }
  EXPECT_FALSE(resync.pool_id("scene"));

  // The next connection starts over: attach, then resume from the same version.
  EXPECT_EQ(reconnect({{"scene", 2}}).at("scene"), (protocol::Resume{2, 77, 6}));
}

TEST_F(ResyncTest, SeveralPoolsEachResumeTheirOwnWayAndReadyWaitsForTheLast) {
  resync.connected();
  subscribe("changed", 1, 77, 5);
  subscribe("rewound", 2, 77, 5);
  subscribe("refused", 3, 77, 5);
  resync.attached(info("plain", 4), std::nullopt);
  const auto resumes = reconnect({{"changed", 11}, {"rewound", 12}, {"refused", 13}, {"plain", 14}});
  EXPECT_EQ(resumes.size(), 3u) << "an unsubscribed pool was resumed";

  const struct {
    const char* pool;
    Message reply;
    const char* delivered;  // "update", "snapshot" or "" (none)
  } replies[] = {
      {"changed", resumed(ResumeMode::Changes, 77, 5, update_of(11, 8, 3, {})), "update"},
      {"rewound", resumed(ResumeMode::FullSnapshot, 77, 5, full(12, 8, 1)), "snapshot"},
      {"refused", ErrorMessage{ErrorCode::PermissionDenied, "may not read 'refused'"}, ""},
  };
  for (std::size_t i = 0; i < std::size(replies); ++i) {
    const auto& r = replies[i];
    const auto steps = resync.resume_reply(r.pool, r.reply);
    const bool last = i + 1 == std::size(replies);
    EXPECT_EQ(steps.ready, last) << r.pool;
    std::string delivered;
    for (const auto& d : steps.deliver) {
      EXPECT_EQ(d.pool, r.pool);
      delivered = std::holds_alternative<protocol::Update>(d.data) ? "update" : "snapshot";
    }
    EXPECT_EQ(delivered, r.delivered) << r.pool;
    EXPECT_EQ(steps.retry_after.has_value(), last) << r.pool << ": a retry only once all replies are in";
  }
  EXPECT_TRUE(resync.pushed(update_of(11, 9, 1, {})));
  EXPECT_TRUE(resync.pushed(update_of(12, 9, 1, {})));
  EXPECT_FALSE(resync.pushed(update_of(13, 9, 1, {})));
}

TEST_F(ResyncTest, AnUnsubscribeBeforeTheResumeIsAnsweredDeliversNothing) {
  resync.connected();
  subscribe("scene", 1, 77, 6);
  reconnect({{"scene", 1}});
  resync.unsubscribed("scene");
  const auto steps = resync.resume_reply("scene", resumed(ResumeMode::Changes, 77, 6, update_of(1, 7, 1, {})));
  EXPECT_TRUE(steps.deliver.empty());
  EXPECT_TRUE(steps.ready);
  EXPECT_FALSE(resync.pushed(update_of(1, 8, 1, {})));
  EXPECT_EQ(resync.pool_id("scene"), 1u) << "the pool stays attached";
}

TEST_F(ResyncTest, AnAttachWhileASubscriptionWaitsToResumeDoesNotSkipTheResume) {
  resync.connected();
  subscribe("scene", 1, 77, 6);
  reconnect({{"scene", 1}});
  resync.resume_reply("scene", ErrorMessage{ErrorCode::PermissionDenied, "not yet"});

  resync.attached(info("scene", 1), std::nullopt);  // a caller attaches it meanwhile
  const auto retried = by_pool(resync.retry());
  ASSERT_TRUE(retried.contains("scene"));
  EXPECT_EQ(by_pool(resync.attach_reply("scene", info("scene", 1))).size(), 1u) << "no Resume";
}

}  // namespace
}  // namespace aquapool::client::tcp
