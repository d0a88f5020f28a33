#include "pools/pool.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>

#include "pools/elements.hpp"

namespace aquapool::pools {

using protocol::ErrorCode;
using protocol::ProtocolError;

std::uint32_t resolve_element_size(protocol::PoolKind kind, std::uint32_t element_size, std::uint32_t count,
                                   const PoolShapeLimits& limits, std::optional<Error>& error) {
  error.reset();
  std::uint32_t size = element_size;
  if (const auto fixed = fixed_element_size(kind)) {
    if (element_size != 0 && element_size != *fixed) {
      error = Error{ErrorCode::WrongElementSize, std::string(kind_name(kind)) + " elements are " +
                                                     std::to_string(*fixed) + " bytes, not " +
                                                     std::to_string(element_size)};
      return 0;
    }
    size = *fixed;
  } else {
    if (size == 0) size = kDefaultDataElementSize;
    if (size % 4 != 0) {
      error = Error{ErrorCode::WrongElementSize,
                    "data element size " + std::to_string(size) + " is not a whole number of floats"};
      return 0;
    }
  }
  if (count == 0 || count > limits.max_element_count) {
    error = Error{ErrorCode::InvalidArgument, "element count " + std::to_string(count) + " is not in 1.." +
                                                  std::to_string(limits.max_element_count)};
    return 0;
  }
  const std::uint64_t bytes = std::uint64_t{size} * count;
  if (bytes > limits.max_pool_bytes) {
    error = Error{ErrorCode::LimitExceeded, "pool of " + std::to_string(bytes) + " bytes exceeds the limit of " +
                                               std::to_string(limits.max_pool_bytes) + " bytes"};
    return 0;
  }
  return size;
}

Pool::Pool(PoolInfo info)
    : info_(std::move(info)),
      data_(std::size_t{info_.element_size} * info_.element_count, std::byte{0}),
      element_versions_(info_.element_count, 0) {}

Pool::Pool(PoolInfo info, std::int64_t commit_time_ns, std::int64_t present_at_ns, protocol::Bytes data,
           std::vector<std::uint64_t> element_versions)
    : info_(std::move(info)),
      commit_time_ns_(commit_time_ns),
      present_at_ns_(present_at_ns),
      data_(std::move(data)),
      element_versions_(std::move(element_versions)) {
  const std::uint64_t expected = std::uint64_t{info_.element_size} * info_.element_count;
  if (data_.size() != expected || element_versions_.size() != info_.element_count) {
    throw ProtocolError(ErrorCode::MalformedPayload,
                        "pool '" + info_.name + "': " + std::to_string(data_.size()) + " bytes and " +
                            std::to_string(element_versions_.size()) + " element versions for " +
                            std::to_string(info_.element_count) + " elements of " +
                            std::to_string(info_.element_size) + " bytes");
  }
  for (const auto v : element_versions_) {
    if (v > info_.version) {
      throw ProtocolError(ErrorCode::MalformedPayload, "pool '" + info_.name + "': an element has version " +
                                                           std::to_string(v) + ", newer than the pool's " +
                                                           std::to_string(info_.version));
    }
  }
}

std::span<const std::byte> Pool::element(std::uint32_t index) const {
  if (index >= info_.element_count) {
    throw ProtocolError(ErrorCode::IndexOutOfRange, "element " + std::to_string(index) + " of pool '" + info_.name +
                                                        "' (" + std::to_string(info_.element_count) + " elements)");
  }
  return std::span(data_).subspan(std::size_t{index} * info_.element_size, info_.element_size);
}

std::uint64_t Pool::element_version(std::uint32_t index) const {
  element(index);  // the range check and its error
  return element_versions_[index];
}

std::optional<Error> Pool::validate(std::span<const ElementRange> ranges) const {
  if (ranges.empty()) return Error{ErrorCode::InvalidArgument, "write batch to '" + info_.name + "' is empty"};
  for (const auto& r : ranges) {
    const std::uint64_t end = std::uint64_t{r.first} + r.count;
    if (r.count == 0 || end > info_.element_count) {
      return Error{ErrorCode::IndexOutOfRange, "elements " + std::to_string(r.first) + ".." + std::to_string(end) +
                                                   " are outside pool '" + info_.name + "' of " +
                                                   std::to_string(info_.element_count) + " elements"};
    }
    const std::uint64_t expected = std::uint64_t{r.count} * info_.element_size;
    if (r.bytes.size() != expected) {
      return Error{ErrorCode::WrongElementSize, std::to_string(r.bytes.size()) + " bytes for " +
                                                    std::to_string(r.count) + " elements of pool '" + info_.name +
                                                    "', expected " + std::to_string(expected)};
    }
  }
  return std::nullopt;
}

void Pool::write_ranges(std::span<const ElementRange> ranges, std::uint64_t version) {
  for (const auto& r : ranges) {
    std::memcpy(data_.data() + std::size_t{r.first} * info_.element_size, r.bytes.data(), r.bytes.size());
    std::fill_n(element_versions_.begin() + r.first, r.count, version);
  }
}

std::uint64_t Pool::commit(std::span<const ElementRange> ranges, std::int64_t commit_time_ns,
                           std::int64_t present_at_ns) {
  if (auto error = validate(ranges)) throw ProtocolError(error->code, error->message);
  info_.version += 1;
  commit_time_ns_ = commit_time_ns;
  present_at_ns_ = present_at_ns;
  write_ranges(ranges, info_.version);
  return info_.version;
}

bool Pool::apply_update(const protocol::Update& update) {
  if (update.version <= info_.version) return false;
  if (auto error = validate(update.ranges)) throw ProtocolError(error->code, error->message);
  info_.version = update.version;
  commit_time_ns_ = update.commit_time_ns;
  present_at_ns_ = update.present_at_ns;
  write_ranges(update.ranges, update.version);
  return true;
}

void Pool::apply_snapshot(const protocol::Snapshot& snapshot) {
  if (snapshot.pool.element_size != info_.element_size || snapshot.pool.element_count != info_.element_count ||
      snapshot.data.size() != data_.size()) {
    throw ProtocolError(ErrorCode::WrongElementSize, "snapshot of pool '" + info_.name + "' has shape " +
                                                         std::to_string(snapshot.pool.element_count) + "×" +
                                                         std::to_string(snapshot.pool.element_size) + ", expected " +
                                                         std::to_string(info_.element_count) + "×" +
                                                         std::to_string(info_.element_size));
  }
  info_.version = snapshot.pool.version;
  commit_time_ns_ = snapshot.commit_time_ns;
  present_at_ns_ = snapshot.present_at_ns;
  data_ = snapshot.data;
  std::fill(element_versions_.begin(), element_versions_.end(), snapshot.pool.version);
}

void Pool::catch_up_to(const Pool& newer) {
  if (newer.info_.element_size != info_.element_size || newer.info_.element_count != info_.element_count ||
      newer.info_.version < info_.version) {
    throw std::logic_error("pool '" + info_.name + "' at version " + std::to_string(info_.version) +
                           " cannot catch up to a copy of another shape or an older version");
  }
  const auto since = info_.version;
  const std::size_t size = info_.element_size;
  const auto& versions = newer.element_versions_;
  for (std::size_t first = 0; first < versions.size();) {
    if (versions[first] <= since) {
      ++first;
      continue;
    }
    std::size_t end = first + 1;  // one copy per run of changed elements
    while (end < versions.size() && versions[end] > since) ++end;
    std::memcpy(data_.data() + first * size, newer.data_.data() + first * size, (end - first) * size);
    std::copy(versions.begin() + static_cast<std::ptrdiff_t>(first), versions.begin() + static_cast<std::ptrdiff_t>(end),
              element_versions_.begin() + static_cast<std::ptrdiff_t>(first));
    first = end;
  }
  info_ = newer.info_;
  commit_time_ns_ = newer.commit_time_ns_;
  present_at_ns_ = newer.present_at_ns_;
}

protocol::Snapshot Pool::snapshot() const {
  protocol::Snapshot s;
  s.pool = info_;
  s.commit_time_ns = commit_time_ns_;
  s.present_at_ns = present_at_ns_;
  s.data = data_;
  return s;
}

void DirtySet::mark(std::span<const ElementRange> ranges) {
  for (const auto& r : ranges) {
    for (std::uint32_t i = r.first; i < r.first + r.count; ++i) bits_[i / 64] |= std::uint64_t{1} << (i % 64);
  }
  commits_ += 1;
}

void DirtySet::mark_all(std::uint32_t element_count) {
  for (std::uint32_t i = 0; i < element_count; ++i) bits_[i / 64] |= std::uint64_t{1} << (i % 64);
  commits_ += 1;
}

protocol::Update DirtySet::take_update(const Pool& pool) {
  // Turn set bits into maximal runs so that a dense change travels as one range.
  std::vector<ElementRange> ranges;
  const std::uint32_t n = pool.element_count();
  std::uint32_t i = 0;
  while (i < n) {
    const std::uint64_t word = bits_[i / 64] >> (i % 64);
    if (word == 0) {
      i = (i / 64 + 1) * 64;
      continue;
    }
    i += static_cast<std::uint32_t>(std::countr_zero(word));
    if (i >= n) break;
    const std::uint32_t first = i;
    while (i < n && (bits_[i / 64] >> (i % 64) & 1u)) ++i;
    ranges.push_back({first, i - first, {}});
  }
  const auto commits = commits_;
  std::fill(bits_.begin(), bits_.end(), 0);
  commits_ = 0;
  return make_update(pool, ranges, commits);
}

protocol::Update make_update(const Pool& pool, std::span<const ElementRange> ranges, std::uint32_t commits) {
  protocol::Update u;
  u.pool_id = pool.info().pool_id;
  u.version = pool.version();
  u.commit_time_ns = pool.commit_time_ns();
  u.present_at_ns = pool.present_at_ns();
  u.commits = commits;
  u.ranges.reserve(ranges.size());
  const auto data = pool.data();
  const std::size_t size = pool.element_size();
  for (const auto& r : ranges) {
    const auto begin = data.begin() + static_cast<std::ptrdiff_t>(std::size_t{r.first} * size);
    u.ranges.push_back({r.first, r.count, Bytes(begin, begin + static_cast<std::ptrdiff_t>(std::size_t{r.count} * size))});
  }
  return u;
}

}  // namespace aquapool::pools
