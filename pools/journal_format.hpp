#pragma once
// The bytes of aquapoold's journal and snapshot files (docs/JOURNAL.md). No I/O:
// server/journal.hpp reads and writes the files, this says what is in them.
//
//   file   := magic[8] record*            magic "AQPJRNL1" (journal) or "AQPSNAP1" (snapshot)
//   record := u32 length | u32 crc32c | payload[length]
// crc32c covers the four length bytes and the payload, so a torn write, a flipped bit
// or a length that points into the middle of the next record all fail the check.
// A journal holds PoolCreated and Commit records; a snapshot holds one PoolState per
// pool, in pool-id order, then one SnapshotEnd naming how many came before it.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "protocol/messages.hpp"

namespace aquapool::pools {

enum class FileKind { Journal, Snapshot };

inline constexpr std::size_t kFileMagicSize = 8;
inline constexpr std::size_t kRecordHeaderSize = 8;
// Larger than any pool's state (bounded by the max message size, 256 MiB at most).
inline constexpr std::uint32_t kMaxRecordPayload = 300u << 20;

// A pool came into being. owner is the allocating client's name ("" for a pool the
// config declared); the per-client allocation quota counts it across restarts.
struct PoolCreated {
  protocol::PoolInfo info;  // version is not used
  std::string owner;

  bool operator==(const PoolCreated&) const = default;
};

// One acknowledged commit: the batch as applied and the version it produced.
struct CommitRecord {
  std::uint32_t pool_id = 0;
  std::uint64_t version = 0;
  std::int64_t commit_time_ns = 0;
  std::int64_t present_at_ns = 0;
  std::vector<protocol::ElementRange> ranges;

  bool operator==(const CommitRecord&) const = default;
};

// A whole pool in a snapshot, versions and all.
struct PoolState {
  protocol::PoolInfo info;  // version is the pool's version
  std::string owner;
  std::int64_t commit_time_ns = 0;
  std::int64_t present_at_ns = 0;
  protocol::Bytes data;
  std::vector<std::uint64_t> element_versions;

  bool operator==(const PoolState&) const = default;
};

struct SnapshotEnd {
  std::uint32_t pool_count = 0;

  bool operator==(const SnapshotEnd&) const = default;
};

using JournalRecord = std::variant<PoolCreated, CommitRecord, PoolState, SnapshotEnd>;

std::span<const std::byte> file_magic(FileKind kind);

// Appends one framed record to `out`.
void append_record(const JournalRecord& record, protocol::Bytes& out);
// The same for a commit, straight from the batch's ranges (no copy of the bytes).
void append_commit(std::uint32_t pool_id, std::uint64_t version, std::int64_t commit_time_ns,
                   std::int64_t present_at_ns, std::span<const protocol::ElementRange> ranges, protocol::Bytes& out);

// Walks the records of a whole file. next() returns each good record in order and
// stops (nullopt) at the end or at the first record that is cut short, fails its
// checksum or does not decode; problem() then says which and where.
class RecordReader {
 public:
  RecordReader(std::span<const std::byte> file, FileKind kind);

  std::optional<JournalRecord> next();

  // Bytes from the start of the file through the last good record: where a journal
  // is cut back to before appending.
  std::size_t good_bytes() const { return position_; }
  // Set when reading stopped before the end of the file.
  const std::optional<std::string>& problem() const { return problem_; }
  // After a problem: whether a good record starts anywhere after the bad one, i.e.
  // the damage is in the middle of the file, not a torn tail.
  bool good_record_after_problem() const;

 private:
  std::span<const std::byte> file_;
  std::size_t position_ = 0;
  std::optional<std::string> problem_;

  bool record_checks_at(std::size_t offset) const;
};

}  // namespace aquapool::pools
