#include "pools/journal_format.hpp"

#include <algorithm>

#include "pools/crc32c.hpp"
#include "protocol/byte_io.hpp"

namespace aquapool::pools {

using protocol::ByteReader;
using protocol::ByteWriter;

namespace {

enum class RecordType : std::uint8_t { PoolCreated = 1, Commit = 2, PoolState = 3, SnapshotEnd = 4 };

constexpr char kJournalMagic[] = "AQPJRNL1";
constexpr char kSnapshotMagic[] = "AQPSNAP1";

void put_info(ByteWriter& w, const protocol::PoolInfo& info) {
  w.integer(info.pool_id);
  w.string(info.name);
  w.integer(static_cast<std::uint8_t>(info.kind));
  w.integer(info.element_size);
  w.integer(info.element_count);
}

void put_ranges(ByteWriter& w, std::span<const protocol::ElementRange> ranges) {
  w.integer(static_cast<std::uint32_t>(ranges.size()));
  for (const auto& r : ranges) {
    w.integer(r.first);
    w.integer(r.count);
    w.blob(r.bytes);
  }
}

void put_payload(ByteWriter& w, const PoolCreated& r) {
  w.integer(static_cast<std::uint8_t>(RecordType::PoolCreated));
  put_info(w, r.info);
  w.string(r.owner);
}
void put_payload(ByteWriter& w, const CommitRecord& r) {
  w.integer(static_cast<std::uint8_t>(RecordType::Commit));
  w.integer(r.pool_id);
  w.integer(r.version);
  w.integer(r.commit_time_ns);
  w.integer(r.present_at_ns);
  put_ranges(w, r.ranges);
}
void put_payload(ByteWriter& w, const PoolState& r) {
  w.integer(static_cast<std::uint8_t>(RecordType::PoolState));
  put_info(w, r.info);
  w.string(r.owner);
  w.integer(r.info.version);
  w.integer(r.commit_time_ns);
  w.integer(r.present_at_ns);
  w.blob(r.data);
  w.integer(static_cast<std::uint32_t>(r.element_versions.size()));
  for (const auto v : r.element_versions) w.integer(v);
}
void put_payload(ByteWriter& w, const SnapshotEnd& r) {
  w.integer(static_cast<std::uint8_t>(RecordType::SnapshotEnd));
  w.integer(r.pool_count);
}

// Frames whatever `write_payload` appends: length and checksum go in front of it.
template <typename WritePayload>
void frame(protocol::Bytes& out, WritePayload&& write_payload) {
  const std::size_t start = out.size();
  out.resize(start + kRecordHeaderSize);
  ByteWriter w(out);
  write_payload(w);
  const auto length = static_cast<std::uint32_t>(out.size() - start - kRecordHeaderSize);
  protocol::Bytes header;
  ByteWriter hw(header);
  hw.integer(length);
  std::copy(header.begin(), header.end(), out.begin() + static_cast<std::ptrdiff_t>(start));
  const std::uint32_t crc = crc32c(std::span(out).subspan(start + kRecordHeaderSize),
                                   crc32c(std::span(out).subspan(start, 4)));
  header.clear();
  hw.integer(crc);
  std::copy(header.begin(), header.end(), out.begin() + static_cast<std::ptrdiff_t>(start + 4));
}

protocol::PoolInfo get_info(ByteReader& r) {
  protocol::PoolInfo info;
  info.pool_id = r.integer<std::uint32_t>("pool id");
  info.name = r.string("pool name", protocol::kMaxNameLength);
  const auto kind = r.integer<std::uint8_t>("pool kind");
  if (r.ok() && (kind < 1 || kind > 4)) r.fail("pool kind " + std::to_string(kind) + " is not 1..4");
  info.kind = static_cast<protocol::PoolKind>(kind);
  info.element_size = r.integer<std::uint32_t>("element size");
  info.element_count = r.integer<std::uint32_t>("element count");
  return info;
}

std::vector<protocol::ElementRange> get_ranges(ByteReader& r) {
  constexpr std::size_t kMinRangeSize = 12;  // first, count, blob length
  const auto n = r.count("range count", kMinRangeSize);
  std::vector<protocol::ElementRange> ranges;
  ranges.reserve(n);
  for (std::uint32_t i = 0; i < n && r.ok(); ++i) {
    protocol::ElementRange range;
    range.first = r.integer<std::uint32_t>("range first");
    range.count = r.integer<std::uint32_t>("range count");
    range.bytes = r.blob("range bytes");
    ranges.push_back(std::move(range));
  }
  return ranges;
}

std::optional<JournalRecord> decode_payload(std::span<const std::byte> payload, std::string& failure) {
  ByteReader r(payload);
  const auto type = static_cast<RecordType>(r.integer<std::uint8_t>("record type"));
  JournalRecord record;
  switch (type) {
    case RecordType::PoolCreated: {
      PoolCreated c;
      c.info = get_info(r);
      c.owner = r.string("owner", protocol::kMaxNameLength);
      record = std::move(c);
      break;
    }
    case RecordType::Commit: {
      CommitRecord c;
      c.pool_id = r.integer<std::uint32_t>("pool id");
      c.version = r.integer<std::uint64_t>("version");
      c.commit_time_ns = r.integer<std::int64_t>("commit time");
      c.present_at_ns = r.integer<std::int64_t>("present at");
      c.ranges = get_ranges(r);
      record = std::move(c);
      break;
    }
    case RecordType::PoolState: {
      PoolState s;
      s.info = get_info(r);
      s.owner = r.string("owner", protocol::kMaxNameLength);
      s.info.version = r.integer<std::uint64_t>("version");
      s.commit_time_ns = r.integer<std::int64_t>("commit time");
      s.present_at_ns = r.integer<std::int64_t>("present at");
      s.data = r.blob("pool data");
      const auto n = r.count("element version count", 8);
      s.element_versions.reserve(n);
      for (std::uint32_t i = 0; i < n && r.ok(); ++i) s.element_versions.push_back(r.integer<std::uint64_t>("element version"));
      record = std::move(s);
      break;
    }
    case RecordType::SnapshotEnd:
      record = SnapshotEnd{r.integer<std::uint32_t>("pool count")};
      break;
    default:
      if (r.ok()) r.fail("record type " + std::to_string(static_cast<unsigned>(type)) + " is unknown");
  }
  if (r.ok() && r.remaining() != 0) r.fail(std::to_string(r.remaining()) + " bytes after the record's fields");
  if (!r.ok()) {
    failure = r.failure();
    return std::nullopt;
  }
  return record;
}

std::uint32_t read_u32(std::span<const std::byte> bytes) {
  ByteReader r(bytes);
  return r.integer<std::uint32_t>("u32");
}

}  // namespace

std::span<const std::byte> file_magic(FileKind kind) {
  const char* magic = kind == FileKind::Journal ? kJournalMagic : kSnapshotMagic;
  return std::as_bytes(std::span(magic, kFileMagicSize));
}

void append_record(const JournalRecord& record, protocol::Bytes& out) {
  frame(out, [&](ByteWriter& w) { std::visit([&](const auto& r) { put_payload(w, r); }, record); });
}

void append_commit(std::uint32_t pool_id, std::uint64_t version, std::int64_t commit_time_ns,
                   std::int64_t present_at_ns, std::span<const protocol::ElementRange> ranges, protocol::Bytes& out) {
  frame(out, [&](ByteWriter& w) {
    w.integer(static_cast<std::uint8_t>(RecordType::Commit));
    w.integer(pool_id);
    w.integer(version);
    w.integer(commit_time_ns);
    w.integer(present_at_ns);
    put_ranges(w, ranges);
  });
}

RecordReader::RecordReader(std::span<const std::byte> file, FileKind kind) : file_(file) {
  const auto magic = file_magic(kind);
  const char* what = kind == FileKind::Journal ? "journal" : "snapshot";
  if (file_.size() < kFileMagicSize) {
    problem_ = std::string("the file is ") + std::to_string(file_.size()) + " bytes, shorter than the " + what +
               " header";
  } else if (!std::equal(magic.begin(), magic.end(), file_.begin())) {
    problem_ = std::string("the file does not start with the ") + what + " magic";
  } else {
    position_ = kFileMagicSize;
  }
}

bool RecordReader::record_checks_at(std::size_t offset) const {
  if (file_.size() - offset < kRecordHeaderSize) return false;
  const std::uint32_t length = read_u32(file_.subspan(offset, 4));
  if (length > kMaxRecordPayload || file_.size() - offset - kRecordHeaderSize < length) return false;
  const std::uint32_t stored = read_u32(file_.subspan(offset + 4, 4));
  return crc32c(file_.subspan(offset + kRecordHeaderSize, length), crc32c(file_.subspan(offset, 4))) == stored;
}

std::optional<JournalRecord> RecordReader::next() {
  if (problem_ || position_ == file_.size()) return std::nullopt;
  const std::size_t left = file_.size() - position_;
  const std::string where = "record at byte " + std::to_string(position_);
  if (left < kRecordHeaderSize) {
    problem_ = where + ": " + std::to_string(left) + " bytes, shorter than a record header";
    return std::nullopt;
  }
  const std::uint32_t length = read_u32(file_.subspan(position_, 4));
  if (length > kMaxRecordPayload) {
    problem_ = where + ": length " + std::to_string(length) + " exceeds the limit of " +
               std::to_string(kMaxRecordPayload);
    return std::nullopt;
  }
  if (left - kRecordHeaderSize < length) {
    problem_ = where + ": length " + std::to_string(length) + " but only " +
               std::to_string(left - kRecordHeaderSize) + " bytes follow (torn write)";
    return std::nullopt;
  }
  if (!record_checks_at(position_)) {
    problem_ = where + ": checksum mismatch";
    return std::nullopt;
  }
  std::string failure;
  auto record = decode_payload(file_.subspan(position_ + kRecordHeaderSize, length), failure);
  if (!record) {
    problem_ = where + ": " + failure;
    return std::nullopt;
  }
  position_ += kRecordHeaderSize + length;
  return record;
}

bool RecordReader::good_record_after_problem() const {
  if (!problem_ || position_ < kFileMagicSize) return false;
  // Every offset is tried, so the bytes checksummed are bounded: past the budget the
  // damage is called mid-file, the answer that refuses rather than drops data.
  constexpr std::size_t kScanBudget = std::size_t{1} << 30;
  std::size_t scanned = 0;
  for (std::size_t offset = position_ + 1; offset + kRecordHeaderSize <= file_.size(); ++offset) {
    const std::uint32_t length = read_u32(file_.subspan(offset, 4));
    if (length == 0 || length > file_.size() - offset - kRecordHeaderSize) continue;
    scanned += length;
    if (scanned > kScanBudget || record_checks_at(offset)) return true;
  }
  return false;
}

}  // namespace aquapool::pools
