// aquapoold's journal against real processes: restarts, SIGKILLs under load, a torn
// tail, a damaged journal and a damaged snapshot (docs/JOURNAL.md).

#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "client/client.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/server_process.hpp"
#include "tests/support/server_stats.hpp"

namespace aquapool::client {
namespace {

using namespace std::chrono_literals;
using test::ServerProcess;

constexpr std::uint32_t kWriters = 30;

// A writer that gives up with its server: a SIGKILL ends its calls instead of a reconnect.
ClientOptions options_for(std::uint16_t port, const std::string& name) {
  auto o = test::client_options(port, "writer", name);
  o.reconnect = false;
  o.clock_sync = false;
  return o;
}

protocol::Bytes u64_bytes(std::uint64_t value) {
  protocol::Bytes bytes(8);
  std::memcpy(bytes.data(), &value, 8);
  return bytes;
}

std::uint64_t u64_of(std::span<const std::byte> bytes) {
  std::uint64_t value = 0;
  std::memcpy(&value, bytes.data(), 8);
  return value;
}

std::vector<std::byte> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> bytes(chars.size());
  std::memcpy(bytes.data(), chars.data(), chars.size());
  return bytes;
}

void write_file(const std::filesystem::path& path, const std::vector<std::byte>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::uint64_t stat_value(Client& client, const std::string& name) { return test::stat_value(client.stats(), name); }

// One counter of the server on `port`, asked by a client of its own.
std::uint64_t server_stat(std::uint16_t port, const std::string& name) {
  Client observer(options_for(port, "observer"));
  return stat_value(observer, name);
}

// A pool's state as a fresh subscriber sees it.
struct Seen {
  std::uint64_t version = 0;
  std::vector<std::uint64_t> values, element_versions;
};

Seen look(std::uint16_t port, const std::string& pool) {
  Client reader(options_for(port, "looker"));
  const auto handle = reader.attach(pool);
  reader.subscribe(handle);
  auto replica = reader.reader(handle);
  const auto& state = replica.acquire();
  Seen seen{state.version(), {}, {}};
  for (std::uint32_t i = 0; i < state.element_count(); ++i) {
    seen.values.push_back(state.element_size() >= 8 ? u64_of(state.element(i)) : 0);
    seen.element_versions.push_back(state.element_version(i));
  }
  return seen;
}

class DurabilityIntegrationTest : public ::testing::Test {
 protected:
  std::filesystem::path journal_dir = std::filesystem::temp_directory_path() /
                                      ("aquapool-journal-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());

  void TearDown() override { std::filesystem::remove_all(journal_dir); }

  std::vector<std::string> journal_args(std::vector<std::string> more = {}) const {
    std::vector<std::string> args = {"--journal-dir", journal_dir.string()};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  }

  // Allocates "counters" (n elements of one u64) and writes element i = i + round for `commits` rounds.
  static void write_counters(std::uint16_t port, std::uint32_t n, std::uint32_t commits) {
    Client writer(options_for(port, "counter-writer"));
    const auto pool = writer.allocate("counters", protocol::PoolKind::Data, n, 8);
    for (std::uint32_t c = 0; c < commits; ++c) writer.write_element(pool, c % n, u64_bytes(c));
  }
};

TEST_F(DurabilityIntegrationTest, RestartKeepsPoolsValuesAndVersions) {
  ServerProcess server({.extra_args = journal_args({"--fsync", "always"})});
  write_counters(server.port(), 4, 10);
  const Seen before = look(server.port(), "counters");
  ASSERT_EQ(before.version, 10u);

  server.restart();
  const Seen after = look(server.port(), "counters");
  EXPECT_EQ(after.version, before.version);
  EXPECT_EQ(after.values, before.values);
  EXPECT_EQ(after.element_versions, before.element_versions);
  EXPECT_EQ(server_stat(server.port(), "aquapool_restored_pools"), 1u);
  EXPECT_EQ(server_stat(server.port(), "aquapool_restored_commits"), 10u);

  // Versions go on from where they were, never back.
  Client writer(options_for(server.port(), "counter-writer"));
  const auto ack = writer.write_element(writer.attach("counters"), 0, u64_bytes(99));
  EXPECT_EQ(ack.version, 11u);
}

TEST_F(DurabilityIntegrationTest, WithoutAJournalDirNothingIsKept) {
  ServerProcess server;
  write_counters(server.port(), 2, 3);
  server.restart();
  Client client(options_for(server.port(), "looker"));
  EXPECT_THROW(client.attach("counters"), protocol::ProtocolError);
}

// The crash test: SIGKILL aquapoold 20 times while 30 writers commit; after
// each restart every acknowledged commit is there and no version went down.
TEST_F(DurabilityIntegrationTest, TwentySigkillsUnderThirtyWritersLoseNoAcknowledgedCommit) {
  // A small compaction threshold, so that some kills land during or right after a compaction.
  ServerProcess server({.extra_args = journal_args({"--journal-compact-bytes", "65536"})});
  {
    Client setup(options_for(server.port(), "setup"));
    setup.allocate("crash", protocol::PoolKind::Data, kWriters, 8);
  }
  std::vector<std::uint64_t> acked_value(kWriters, 0), acked_version(kWriters, 0);
  std::uint64_t last_seen_version = 0;
  std::uint64_t total_acks = 0;

  for (int round = 0; round < 20; ++round) {
    std::atomic<bool> stop{false};
    std::atomic<std::uint64_t> round_acks{0};
    std::mutex mutex;
    std::vector<std::thread> writers;
    for (std::uint32_t w = 0; w < kWriters; ++w) {
      writers.emplace_back([&, w] {
        try {
          Client client(options_for(server.port(), "writer-" + std::to_string(w)));
          const auto pool = client.attach("crash");
          while (!stop) {
            std::uint64_t next;
            {
              std::lock_guard lock(mutex);
              next = acked_value[w] + 1;
            }
            const auto ack = client.write_element(pool, w, u64_bytes(next));
            std::lock_guard lock(mutex);
            acked_value[w] = next;
            acked_version[w] = std::max(acked_version[w], ack.version);
            ++round_acks;
          }
        } catch (const protocol::ProtocolError&) {
          // The server died under this writer: whatever it acknowledged is checked below.
        }
      });
    }
    // Kill once a round's worth of commits is in.
    const std::uint64_t wanted = 200 + 37 * static_cast<std::uint64_t>(round % 7);
    const auto enough = test::eventually("round " + std::to_string(round) + "'s " + std::to_string(wanted) + " acks",
                                         [&] { return round_acks >= wanted; }, {.interval = 2ms});
    server.signal(SIGKILL);
    stop = true;
    for (auto& t : writers) t.join();
    total_acks += round_acks;
    ASSERT_TRUE(enough) << "the writers stalled";

    server.restart();
    const Seen seen = look(server.port(), "crash");
    ASSERT_GE(seen.version, last_seen_version) << "round " << round << ": the pool's version went down";
    last_seen_version = seen.version;
    for (std::uint32_t w = 0; w < kWriters; ++w) {
      // The acknowledged value, or the one after it whose ack the kill cut off.
      EXPECT_GE(seen.values[w], acked_value[w]) << "round " << round << ", writer " << w << ": acknowledged commit lost";
      EXPECT_LE(seen.values[w], acked_value[w] + 1) << "round " << round << ", writer " << w;
      EXPECT_GE(seen.element_versions[w], acked_version[w]) << "round " << round << ", writer " << w;
      EXPECT_GE(seen.version, acked_version[w]);
    }
    if (HasFailure()) return;
  }
  EXPECT_GE(total_acks, 20u * 200u);
}

TEST_F(DurabilityIntegrationTest, ATornTailIsDroppedCountedAndTheRestKept) {
  ServerProcess server({.extra_args = journal_args()});
  write_counters(server.port(), 4, 8);
  ASSERT_EQ(server.stop(), 0);

  // What a crash in the middle of an append leaves: a header promising 100 bytes, 10 of them written.
  const auto journal = journal_dir / "journal.aqpj";
  auto bytes = read_file(journal);
  const std::uint8_t torn[] = {100, 0, 0, 0, 1, 2, 3, 4, 2, 1, 0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto b : torn) bytes.push_back(std::byte{b});
  write_file(journal, bytes);

  server.restart();
  EXPECT_EQ(server_stat(server.port(), "aquapool_journal_torn_bytes_dropped"), 18u);
  EXPECT_EQ(look(server.port(), "counters").version, 8u);

  // The tail was cut off the file: new commits follow the good records and survive another restart.
  write_counters(server.port(), 4, 2);
  server.restart();
  EXPECT_EQ(look(server.port(), "counters").version, 10u);
}

TEST_F(DurabilityIntegrationTest, DamageInTheMiddleOfTheJournalRefusesToStart) {
  {
    ServerProcess server({.extra_args = journal_args()});
    write_counters(server.port(), 4, 8);
  }
  const auto journal = journal_dir / "journal.aqpj";
  auto bytes = read_file(journal);
  bytes[bytes.size() / 2] ^= std::byte{0x40};
  write_file(journal, bytes);

  auto args = journal_args({"--port", "0"});
  const auto run = test::run_aquapoold(args);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("is corrupt"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("good records follow it"), std::string::npos) << run.output;
}

TEST_F(DurabilityIntegrationTest, CompactionKeepsStateAndACorruptSnapshotRefusesToStart) {
  std::uint64_t version = 0;
  {
    ServerProcess server({.extra_args = journal_args({"--journal-compact-bytes", "4096"})});
    Client writer(options_for(server.port(), "big-writer"));
    const auto pool = writer.allocate("blocks", protocol::PoolKind::Data, 4, 256);
    protocol::Bytes block(256, std::byte{7});
    for (int i = 0; i < 40; ++i) version = writer.write_element(pool, static_cast<std::uint32_t>(i % 4), block).version;
    EXPECT_GE(stat_value(writer, "aquapool_journal_compactions_total"), 1u);
  }
  ASSERT_TRUE(std::filesystem::exists(journal_dir / "snapshot.aqps"));
  {
    ServerProcess server({.extra_args = journal_args({"--journal-compact-bytes", "4096"})});
    EXPECT_EQ(look(server.port(), "blocks").version, version);
  }

  const auto snapshot = journal_dir / "snapshot.aqps";
  const auto good = read_file(snapshot);
  const struct {
    const char* what;
    std::vector<std::byte> bytes;
  } cases[] = {
      {"a flipped bit", [&] { auto b = good; b[b.size() / 2] ^= std::byte{1}; return b; }()},
      {"cut short", std::vector<std::byte>(good.begin(), good.end() - 5)},
      {"no end record", std::vector<std::byte>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(good.size() - 13))},
  };
  for (const auto& c : cases) {
    write_file(snapshot, c.bytes);
    const auto run = test::run_aquapoold(journal_args({"--port", "0"}));
    EXPECT_EQ(run.exit_code, 1) << c.what << ": " << run.output;
    EXPECT_NE(run.output.find("snapshot " + snapshot.string() + " is corrupt"), std::string::npos)
        << c.what << ": " << run.output;
    EXPECT_NE(run.output.find("refusing to start"), std::string::npos) << c.what << ": " << run.output;
  }
}

TEST_F(DurabilityIntegrationTest, TheAllocationQuotaCountsAcrossRestarts) {
  ServerProcess server({.extra_args = journal_args({"--max-pools-per-client", "2"})});
  {
    Client client(options_for(server.port(), "greedy"));
    client.allocate("a", protocol::PoolKind::Data, 1, 4);
    client.allocate("b", protocol::PoolKind::Data, 1, 4);
    client.allocate("a", protocol::PoolKind::Data, 1, 4);  // existing pools cost nothing
  }
  server.restart();
  Client client(options_for(server.port(), "greedy"));
  try {
    client.allocate("c", protocol::PoolKind::Data, 1, 4);
    FAIL() << "a third pool was allocated";
  } catch (const protocol::ProtocolError& e) {
    EXPECT_EQ(e.code(), protocol::ErrorCode::LimitExceeded);
    EXPECT_NE(std::string(e.what()).find("--max-pools-per-client"), std::string::npos) << e.what();
  }
  Client other(options_for(server.port(), "modest"));
  other.allocate("c", protocol::PoolKind::Data, 1, 4);
  EXPECT_EQ(stat_value(other, "aquapool_limit_breaches_total{limit=\"max_pools_per_client\"}"), 1u);
}

}  // namespace
}  // namespace aquapool::client
