// The TCP transport's requests in flight, without a socket: replies matched by id in
// any order, deadlines as values, barrier releases, and failing everything at once.

#include "client/tcp/request_table.hpp"

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <set>

namespace aquapool::client::tcp {
namespace {

using namespace std::chrono_literals;
using protocol::ErrorCode;
using protocol::ErrorMessage;
using protocol::Message;
using Clock = RequestTable::Clock;

const Clock::time_point kStart{1h};

// What each request ended with, by request id.
struct Outcomes {
  std::map<std::uint32_t, Message> by_id;
  std::map<std::uint32_t, int> calls;

  RequestTable::Request request(std::uint32_t& id, std::string what = "WriteBatch",
                                std::chrono::milliseconds timeout = 2000ms) {
    return {std::move(what), timeout, [this, &id](const Message& reply) {
              by_id.insert_or_assign(id, reply);
              ++calls[id];
            },
            std::nullopt};
  }
  std::optional<ErrorMessage> error(std::uint32_t id) const {
    const auto it = by_id.find(id);
    if (it == by_id.end()) return std::nullopt;
    if (const auto* e = std::get_if<ErrorMessage>(&it->second)) return *e;
    return std::nullopt;
  }
};

protocol::WriteAck ack(std::uint64_t version) { return {7, version, 0}; }

TEST(RequestTableTest, RepliesEndTheirOwnRequestsInWhateverOrderTheyCome) {
  RequestTable table("127.0.0.1:7400");
  Outcomes seen;
  std::uint32_t a = 0, b = 0, c = 0;
  a = table.add(seen.request(a), kStart);
  b = table.add(seen.request(b), kStart);
  c = table.add(seen.request(c), kStart);
  EXPECT_EQ(table.size(), 3u);

  EXPECT_TRUE(table.resolve(c, ack(3)));
  EXPECT_TRUE(table.resolve(a, ack(1)));
  EXPECT_TRUE(table.resolve(b, ack(2)));

  EXPECT_EQ(table.size(), 0u);
  EXPECT_EQ(std::get<protocol::WriteAck>(seen.by_id.at(a)).version, 1u);
  EXPECT_EQ(std::get<protocol::WriteAck>(seen.by_id.at(b)).version, 2u);
  EXPECT_EQ(std::get<protocol::WriteAck>(seen.by_id.at(c)).version, 3u);
}

TEST(RequestTableTest, AnErrorReplyEndsItsRequestLikeAnyOther) {
  RequestTable table("127.0.0.1:7400");
  Outcomes seen;
  std::uint32_t id = 0;
  id = table.add(seen.request(id), kStart);
  EXPECT_TRUE(table.resolve(id, ErrorMessage{ErrorCode::UnknownPool, "no pool 'scene'"}));
  ASSERT_TRUE(seen.error(id));
  EXPECT_EQ(seen.error(id)->code, ErrorCode::UnknownPool);
}

TEST(RequestTableTest, AReplyNoRequestWaitsForEndsNothing) {
  RequestTable table("127.0.0.1:7400");
  Outcomes seen;
  std::uint32_t answered = 0, waiting = 0;
  answered = table.add(seen.request(answered), kStart);
  waiting = table.add(seen.request(waiting), kStart);
  ASSERT_TRUE(table.resolve(answered, ack(1)));

  const struct {
    const char* why;
    std::uint32_t id;
  } cases[] = {
      {"a push's id", 0},
      {"an id never used", waiting + 1000},
      {"an id answered before", answered},
  };
  for (const auto& c : cases) EXPECT_FALSE(table.resolve(c.id, ack(9))) << c.why;
  EXPECT_EQ(seen.calls[answered], 1) << "a request ended twice";
  EXPECT_FALSE(seen.by_id.contains(waiting));
  EXPECT_EQ(table.size(), 1u);
}

TEST(RequestTableTest, IdsAreNeverZeroAndNeverRepeatWhileInFlight) {
  RequestTable table("127.0.0.1:7400");
  Outcomes seen;
  std::set<std::uint32_t> ids;
  for (int i = 0; i < 100; ++i) {
    std::uint32_t id = 0;
    id = table.add(seen.request(id), kStart);
    EXPECT_NE(id, 0u);
    EXPECT_TRUE(ids.insert(id).second) << "id " << id << " given twice";
  }
  EXPECT_FALSE(ids.contains(table.next_id()));
}

TEST(RequestTableTest, ARequestTimesOutAtItsDeadlineAndNotBefore) {
  RequestTable table("127.0.0.1:7400");
  Outcomes seen;
  std::uint32_t id = 0;
  id = table.add(seen.request(id, "WriteBatch", 100ms), kStart);

  EXPECT_EQ(table.expire(kStart + 99ms), 0u);
  EXPECT_FALSE(seen.by_id.contains(id));
  EXPECT_EQ(table.expire(kStart + 100ms), 1u);
  const auto error = seen.error(id);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code, ErrorCode::Timeout);
  EXPECT_EQ(error->message, "no reply to WriteBatch from 127.0.0.1:7400 within 100 ms");

  EXPECT_FALSE(table.resolve(id, ack(1))) << "a reply after the deadline still ended the request";
  EXPECT_EQ(seen.calls[id], 1);
  EXPECT_EQ(table.expire(kStart + 1h), 0u);
}

TEST(RequestTableTest, ExpireEndsOnlyTheRequestsDueAndTheNextDeadlineIsTheEarliestLeft) {
  RequestTable table("127.0.0.1:7400");
  Outcomes seen;
  std::uint32_t slow = 0, fast = 0, middle = 0;
  slow = table.add(seen.request(slow, "ListPools", 3000ms), kStart);
  fast = table.add(seen.request(fast, "ClockPing", 1000ms), kStart);
  middle = table.add(seen.request(middle, "Attach", 2000ms), kStart);

  const struct {
    std::chrono::milliseconds at;
    std::size_t expired;
    std::optional<std::chrono::milliseconds> next;
  } steps[] = {
      {0ms, 0, 1000ms},
      {1000ms, 1, 2000ms},
      {2500ms, 1, 3000ms},
      {5000ms, 1, std::nullopt},
  };
  for (const auto& s : steps) {
    EXPECT_EQ(table.expire(kStart + s.at), s.expired) << "at " << s.at.count() << " ms";
    const auto next = table.next_deadline();
    if (s.next) {
      ASSERT_TRUE(next) << "at " << s.at.count() << " ms";
      EXPECT_EQ(*next, kStart + *s.next) << "at " << s.at.count() << " ms";
    } else {
      EXPECT_FALSE(next) << "at " << s.at.count() << " ms";
    }
  }
  for (const auto id : {slow, fast, middle}) {
    ASSERT_TRUE(seen.error(id));
    EXPECT_EQ(seen.error(id)->code, ErrorCode::Timeout);
  }
}

TEST(RequestTableTest, FailAllEndsEveryRequestWithTheGivenErrorOnce) {
  RequestTable table("127.0.0.1:7400");
  Outcomes seen;
  std::uint32_t write = 0, barrier = 0;
  write = table.add(seen.request(write), kStart);
  auto arrive = seen.request(barrier, "BarrierArrive", 30s);
  arrive.release = RequestTable::AwaitedRelease{"wall", 1};
  barrier = table.add(std::move(arrive), kStart);

  table.fail_all({ErrorCode::ShuttingDown, "the client is closing"});

  for (const auto id : {write, barrier}) {
    ASSERT_TRUE(seen.error(id));
    EXPECT_EQ(seen.error(id)->code, ErrorCode::ShuttingDown);
    EXPECT_EQ(seen.error(id)->message, "the client is closing");
  }
  EXPECT_EQ(table.size(), 0u);
  EXPECT_FALSE(table.next_deadline());
  EXPECT_FALSE(table.resolve(write, ack(1)));
  EXPECT_EQ(table.release({"wall", 1, 5, 0, 2}), 0u);
  EXPECT_EQ(table.expire(kStart + 1h), 0u);
  EXPECT_EQ(seen.calls[write], 1);
  EXPECT_EQ(seen.calls[barrier], 1);
}

TEST(RequestTableTest, ACompletionMayAddTheNextRequest) {
  RequestTable table("127.0.0.1:7400");
  Outcomes seen;
  std::uint32_t second = 0;
  const auto add_resume = [&](const Message&) { second = table.add(seen.request(second, "Resume"), kStart); };
  const auto first = table.add({"Attach", 2000ms, add_resume, std::nullopt}, kStart);
  ASSERT_TRUE(table.resolve(first, protocol::PoolInfo{}));
  EXPECT_EQ(table.size(), 1u);
  EXPECT_TRUE(table.resolve(second, protocol::Ack{}));
}

TEST(RequestTableTest, ABarrierArrivalEndsOnTheReleaseOfItsGroupForItsFrameOrALaterOne) {
  const struct {
    const char* group;
    std::uint64_t frame;
    bool ends;
  } releases[] = {
      {"wall", 4, false},   // an earlier frame
      {"floor", 5, false},  // another group
      {"wall", 5, true},
      {"wall", 9, true},  // the group was ahead: continue from there
  };
  for (const auto& r : releases) {
    RequestTable table("127.0.0.1:7400");
    Outcomes seen;
    std::uint32_t id = 0;
    auto arrive = seen.request(id, "BarrierArrive", 30s);
    arrive.release = RequestTable::AwaitedRelease{"wall", 5};
    id = table.add(std::move(arrive), kStart);

    EXPECT_EQ(table.release({r.group, r.frame, 3, 0, 2}), r.ends ? 1u : 0u) << r.group << " frame " << r.frame;
    EXPECT_EQ(seen.by_id.contains(id), r.ends) << r.group << " frame " << r.frame;
    if (r.ends) {
      EXPECT_EQ(std::get<protocol::BarrierRelease>(seen.by_id.at(id)).frame, r.frame);
    }
  }
}

TEST(RequestTableTest, ABarrierArrivalIsEndedByAnErrorWithItsIdButNotByAnotherReply) {
  RequestTable table("127.0.0.1:7400");
  Outcomes seen;
  std::uint32_t id = 0;
  auto arrive = seen.request(id, "BarrierArrive", 30s);
  arrive.release = RequestTable::AwaitedRelease{"wall", 1};
  id = table.add(std::move(arrive), kStart);

  EXPECT_FALSE(table.resolve(id, protocol::Ack{}));
  EXPECT_FALSE(seen.by_id.contains(id));
  EXPECT_TRUE(table.resolve(id, ErrorMessage{ErrorCode::InvalidArgument, "barrier group is empty"}));
  ASSERT_TRUE(seen.error(id));
  EXPECT_EQ(seen.error(id)->code, ErrorCode::InvalidArgument);
}

}  // namespace
}  // namespace aquapool::client::tcp
