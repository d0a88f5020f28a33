#include "pools/journal_format.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string_view>

#include "pools/crc32c.hpp"

namespace aquapool::pools {
namespace {

using protocol::Bytes;

Bytes bytes_of(std::string_view text) {
  const auto span = std::as_bytes(std::span(text.data(), text.size()));
  return Bytes(span.begin(), span.end());
}

Bytes file_with(FileKind kind, const std::vector<JournalRecord>& records, std::vector<std::size_t>* ends = nullptr) {
  const auto magic = file_magic(kind);
  Bytes file(magic.begin(), magic.end());
  for (const auto& r : records) {
    append_record(r, file);
    if (ends) ends->push_back(file.size());
  }
  return file;
}

std::vector<JournalRecord> read_all(RecordReader& reader) {
  std::vector<JournalRecord> records;
  while (auto r = reader.next()) records.push_back(std::move(*r));
  return records;
}

protocol::PoolInfo info(std::uint32_t id, const char* name) {
  return {.pool_id = id, .name = name, .kind = protocol::PoolKind::Data, .element_size = 8, .element_count = 4, .version = 0};
}

std::vector<JournalRecord> sample_journal() {
  return {PoolCreated{info(1, "scene"), "animator"},
          CommitRecord{1, 1, 1000, 0, {{0, 2, bytes_of("0123456789abcdef")}}},
          CommitRecord{1, 2, 2000, 2500, {{1, 1, bytes_of("ABCDEFGH")}, {3, 1, bytes_of("abcdefgh")}}}};
}

TEST(Crc32cTest, MatchesTheCastagnoliCheckValue) {
  EXPECT_EQ(crc32c(bytes_of("123456789")), 0xE3069283u);
  EXPECT_EQ(crc32c(bytes_of("")), 0u);
  const auto whole = bytes_of("hello, journal");
  EXPECT_EQ(crc32c(std::span(whole).subspan(5), crc32c(std::span(whole).first(5))), crc32c(whole));
}

// Pins docs/JOURNAL.md's layout, field by field, checksums included (computed for this
// test by an independent CRC-32C), so a change to the format cannot pass unnoticed
// and files written by an earlier aquapoold keep reading.
TEST(JournalFormatTest, AJournalHasTheDocumentedBytes) {
  const Bytes file = file_with(FileKind::Journal, {PoolCreated{info(1, "scene"), "ani"},
                                                   CommitRecord{1, 1, 1000, -5, {{2, 1, bytes_of("ABCDEFGH")}}}});
  const auto b = [](std::initializer_list<int> v) {
    Bytes out;
    for (int x : v) out.push_back(static_cast<std::byte>(x));
    return out;
  };
  Bytes expected = bytes_of("AQPJRNL1");
  for (const Bytes& part : {
           b({26, 0, 0, 0}),              // length of the PoolCreated payload
           b({0x52, 0xd3, 0x1f, 0x6b}),   // crc32c over length and payload
           b({1}),                        // record type PoolCreated
           b({1, 0, 0, 0}),               // pool id
           b({5, 0}), bytes_of("scene"),  // name
           b({4}),                        // kind: data
           b({8, 0, 0, 0}),               // element size
           b({4, 0, 0, 0}),               // element count
           b({3, 0}), bytes_of("ani"),    // owner
           b({53, 0, 0, 0}),              // length of the Commit payload
           b({0xa9, 0xcd, 0x75, 0xef}),   // crc32c
           b({2}),                        // record type Commit
           b({1, 0, 0, 0}),               // pool id
           b({1, 0, 0, 0, 0, 0, 0, 0}),   // version
           b({0xe8, 3, 0, 0, 0, 0, 0, 0}),  // commit time ns: 1000
           b({0xfb, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff}),  // present at ns: -5
           b({1, 0, 0, 0}),               // one range
           b({2, 0, 0, 0}),               // first element
           b({1, 0, 0, 0}),               // element count
           b({8, 0, 0, 0}), bytes_of("ABCDEFGH"),  // the elements' bytes
       }) {
    expected.insert(expected.end(), part.begin(), part.end());
  }
  EXPECT_EQ(file, expected);
}

TEST(JournalFormatTest, EveryRecordTypeRoundTrips) {
  auto state_info = info(2, "pipes");
  state_info.version = 7;
  const std::vector<JournalRecord> records = {
      sample_journal()[0], sample_journal()[1],
      PoolState{state_info, "", 11, 22, Bytes(32, std::byte{9}), {7, 0, 3, 7}}, SnapshotEnd{1}};
  const Bytes file = file_with(FileKind::Snapshot, records);
  RecordReader reader(file, FileKind::Snapshot);
  EXPECT_EQ(read_all(reader), records);
  EXPECT_FALSE(reader.problem());
  EXPECT_EQ(reader.good_bytes(), file.size());
}

TEST(JournalFormatTest, AppendCommitEncodesLikeACommitRecord) {
  const auto journal = sample_journal();
  const auto& commit = std::get<CommitRecord>(journal[2]);
  Bytes direct, via_record;
  append_commit(commit.pool_id, commit.version, commit.commit_time_ns, commit.present_at_ns, commit.ranges, direct);
  append_record(commit, via_record);
  EXPECT_EQ(direct, via_record);
}

TEST(JournalFormatTest, EmptyJournalHasNoRecordsAndNoProblem) {
  const Bytes file = file_with(FileKind::Journal, {});
  RecordReader reader(file, FileKind::Journal);
  EXPECT_FALSE(reader.next());
  EXPECT_FALSE(reader.problem());
}

TEST(JournalFormatTest, WrongMagicOrShortHeaderIsAProblemAtOnce) {
  const Bytes snapshot = file_with(FileKind::Snapshot, {});
  RecordReader as_journal(snapshot, FileKind::Journal);
  EXPECT_FALSE(as_journal.next());
  ASSERT_TRUE(as_journal.problem());
  EXPECT_NE(as_journal.problem()->find("journal magic"), std::string::npos);

  const Bytes short_file = bytes_of("AQP");
  RecordReader short_reader(short_file, FileKind::Journal);
  ASSERT_TRUE(short_reader.problem());
  EXPECT_NE(short_reader.problem()->find("3 bytes"), std::string::npos);
}

// A crash can cut the last append anywhere: every cut keeps exactly the records
// before it and is recognised as a torn tail.
TEST(JournalFormatTest, EveryCutOfTheLastRecordIsATornTail) {
  std::vector<std::size_t> ends;
  const Bytes file = file_with(FileKind::Journal, sample_journal(), &ends);
  for (std::size_t cut = ends[1] + 1; cut < ends[2]; ++cut) {
    const std::span<const std::byte> torn(file.data(), cut);
    RecordReader reader(torn, FileKind::Journal);
    EXPECT_EQ(read_all(reader).size(), 2u) << "cut at " << cut;
    ASSERT_TRUE(reader.problem()) << "cut at " << cut;
    EXPECT_EQ(reader.good_bytes(), ends[1]);
    EXPECT_FALSE(reader.good_record_after_problem()) << "cut at " << cut;
  }
}

TEST(JournalFormatTest, AFlippedBitFailsTheChecksum) {
  std::vector<std::size_t> ends;
  const Bytes file = file_with(FileKind::Journal, sample_journal(), &ends);
  for (std::size_t at = ends[1]; at < ends[2]; ++at) {
    Bytes damaged = file;
    damaged[at] ^= std::byte{0x10};
    RecordReader reader(damaged, FileKind::Journal);
    EXPECT_EQ(read_all(reader).size(), 2u) << "flip at " << at;
    ASSERT_TRUE(reader.problem());
    EXPECT_FALSE(reader.good_record_after_problem()) << "flip at " << at;
  }
}

TEST(JournalFormatTest, DamageBeforeGoodRecordsIsNotATornTail) {
  std::vector<std::size_t> ends;
  Bytes file = file_with(FileKind::Journal, sample_journal(), &ends);
  file[ends[0] + 20] ^= std::byte{0xff};  // inside the first commit
  RecordReader reader(file, FileKind::Journal);
  EXPECT_EQ(read_all(reader).size(), 1u);
  ASSERT_TRUE(reader.problem());
  EXPECT_NE(reader.problem()->find("checksum mismatch"), std::string::npos);
  EXPECT_TRUE(reader.good_record_after_problem());
}

TEST(JournalFormatTest, AnImpossibleLengthIsRefusedBeforeAnyAllocation) {
  Bytes file = file_with(FileKind::Journal, {});
  const std::uint8_t header[8] = {0xff, 0xff, 0xff, 0xff, 0, 0, 0, 0};
  for (const auto b : header) file.push_back(std::byte{b});
  RecordReader reader(file, FileKind::Journal);
  EXPECT_FALSE(reader.next());
  ASSERT_TRUE(reader.problem());
  EXPECT_NE(reader.problem()->find("exceeds the limit"), std::string::npos);
}

TEST(JournalFormatTest, AGoodChecksumOverBadFieldsIsStillRefused) {
  // A record whose checksum matches but whose range count overstates its bytes.
  Bytes file = file_with(FileKind::Journal, {});
  Bytes payload = {std::byte{2}};  // commit
  payload.resize(1 + 4 + 8 + 8 + 8, std::byte{0});
  for (const auto b : {0xff, 0xff, 0xff, 0x0f}) payload.push_back(std::byte(b));
  const auto length = static_cast<std::uint32_t>(payload.size());
  Bytes framed;
  for (int i = 0; i < 4; ++i) framed.push_back(std::byte((length >> (8 * i)) & 0xffu));
  const auto crc = crc32c(payload, crc32c(framed));
  for (int i = 0; i < 4; ++i) framed.push_back(std::byte((crc >> (8 * i)) & 0xffu));
  framed.insert(framed.end(), payload.begin(), payload.end());
  file.insert(file.end(), framed.begin(), framed.end());
  RecordReader reader(file, FileKind::Journal);
  EXPECT_FALSE(reader.next());
  ASSERT_TRUE(reader.problem());
  EXPECT_NE(reader.problem()->find("range count claims"), std::string::npos) << *reader.problem();
}

}  // namespace
}  // namespace aquapool::pools
