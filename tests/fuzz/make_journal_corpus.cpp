// Writes the journal fuzzer's seed corpus: a journal of every journal record, a
// snapshot, a torn journal and an empty one. Run once after a format change:
//   journal_corpus_gen tests/fuzz/corpus/journal

#include <cstdio>
#include <fstream>
#include <string>

#include "pools/journal_format.hpp"

namespace {

namespace pools = aquapool::pools;
using aquapool::protocol::Bytes;

Bytes file(pools::FileKind kind, const std::vector<pools::JournalRecord>& records) {
  const auto magic = pools::file_magic(kind);
  Bytes bytes(magic.begin(), magic.end());
  for (const auto& r : records) pools::append_record(r, bytes);
  return bytes;
}

bool write(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  aquapool::protocol::PoolInfo info{.pool_id = 1, .name = "scene", .kind = aquapool::protocol::PoolKind::Data,
                                    .element_size = 8, .element_count = 2, .version = 0};
  const pools::PoolCreated created{info, "animator"};
  const pools::CommitRecord commit{1, 1, 1000, 2000, {{0, 2, Bytes(16, std::byte{3})}}};
  info.version = 1;
  const pools::PoolState state{info, "animator", 1000, 2000, Bytes(16, std::byte{3}), {1, 1}};

  const Bytes journal = file(pools::FileKind::Journal, {created, commit});
  const Bytes torn(journal.begin(), journal.end() - 7);
  const std::string dir = argv[1];
  const bool ok = write(dir + "/journal.bin", journal) && write(dir + "/torn.bin", torn) &&
                  write(dir + "/empty.bin", file(pools::FileKind::Journal, {})) &&
                  write(dir + "/snapshot.bin", file(pools::FileKind::Snapshot, {state, pools::SnapshotEnd{1}}));
  if (!ok) {
    std::fprintf(stderr, "cannot write the corpus in %s\n", argv[1]);
    return 1;
  }
  return 0;
}
