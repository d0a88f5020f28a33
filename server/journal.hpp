#pragma once
// aquapoold's durability (docs/JOURNAL.md): every pool creation and every commit is
// appended to the journal before it takes effect, so before it is acknowledged; the
// journal is compacted into a snapshot once it outgrows a size; and on start the
// snapshot plus the journal after it give back every pool at its last recorded
// version. A torn tail (a crash mid-append) is cut off and logged; damage anywhere
// else, or any damage to the snapshot, refuses the start rather than serve wrong state.
//
// On the server's one I/O thread: the appends and the fsyncs of `always` happen in
// the commit's handler, the fsyncs of `everysec` on a timer, compaction in a handler
// of its own right after the commit that outgrew the limit.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "server/journal_file.hpp"
#include "server/metrics.hpp"
#include "server/pool_registry.hpp"
#include "server/server_context.hpp"

namespace aquapool::server {

class Journal : public CommitLog {
 public:
  Journal(boost::asio::io_context& io, const ServerOptions& options, Metrics& metrics);

  // Fills `pools` (empty) from the directory's snapshot and journal, cuts off a torn
  // tail and opens the journal for appending; from then on `pools` records into this.
  // Throws std::runtime_error naming the file and the damage.
  void restore(PoolRegistry& pools);
  // Syncs what is pending and stops the sync timer (at shutdown).
  void close();

  std::optional<protocol::Error> pool_created(const protocol::PoolInfo& info, std::string_view owner) override;
  std::optional<protocol::Error> committed(const protocol::WriteBatch& batch, std::uint64_t version,
                                           std::int64_t commit_time_ns) override;

  static std::filesystem::path journal_path(const std::filesystem::path& directory);
  static std::filesystem::path snapshot_path(const std::filesystem::path& directory);

 private:
  void restore_snapshot(PoolRegistry& pools);
  void restore_journal(PoolRegistry& pools);
  std::optional<protocol::Error> append(const protocol::Bytes& record);
  void sync();
  void arm_sync_timer();
  void compact();
  void start_empty_journal();

  boost::asio::io_context& io_;
  const ServerOptions& options_;
  Metrics& metrics_;
  std::filesystem::path directory_;
  PoolRegistry* pools_ = nullptr;
  std::unique_ptr<AppendOnlyFile> file_;
  protocol::Bytes scratch_;  // one record, reused
  std::optional<std::string> failure_;  // after a failed write nothing more is accepted
  bool compaction_posted_ = false;
  bool closed_ = false;
  boost::asio::steady_timer sync_timer_;
};

}  // namespace aquapool::server
