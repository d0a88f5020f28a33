// libFuzzer target for the journal and snapshot reader (pools/journal_format.hpp).
// Beyond "does not crash": every record read back re-encodes to exactly the bytes it
// came from (the format is canonical), reading stops only at the end or with a
// problem named, and the torn-tail scan never claims more than the file holds.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "pools/journal_format.hpp"

namespace {

namespace pools = aquapool::pools;

void check(bool condition) {
  if (!condition) std::abort();
}

void read_as(std::span<const std::byte> input, pools::FileKind kind) {
  pools::RecordReader reader(input, kind);
  std::size_t previous_end = reader.good_bytes();
  while (auto record = reader.next()) {
    aquapool::protocol::Bytes again;
    pools::append_record(*record, again);
    const auto original = input.subspan(previous_end, reader.good_bytes() - previous_end);
    check(std::equal(again.begin(), again.end(), original.begin(), original.end()));
    previous_end = reader.good_bytes();
  }
  check(reader.good_bytes() <= input.size());
  // Reading stops early only with a problem named, and a problem past the header
  // leaves bytes unread.
  if (!reader.problem()) check(reader.good_bytes() == input.size());
  if (reader.problem() && reader.good_bytes() > 0) check(reader.good_bytes() < input.size());
  (void)reader.good_record_after_problem();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto input = std::as_bytes(std::span(data, size));
  read_as(input, pools::FileKind::Journal);
  read_as(input, pools::FileKind::Snapshot);
  return 0;
}
