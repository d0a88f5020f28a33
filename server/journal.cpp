#include "server/journal.hpp"

#include <boost/asio/post.hpp>
#include <chrono>
#include <spdlog/spdlog.h>
#include <stdexcept>

namespace aquapool::server {

namespace asio = boost::asio;
using pools::FileKind;

Journal::Journal(asio::io_context& io, const ServerOptions& options, Metrics& metrics)
    : io_(io), options_(options), metrics_(metrics), directory_(options.journal_dir), sync_timer_(io) {}

std::filesystem::path Journal::journal_path(const std::filesystem::path& directory) {
  return directory / "journal.aqpj";
}
std::filesystem::path Journal::snapshot_path(const std::filesystem::path& directory) {
  return directory / "snapshot.aqps";
}

void Journal::restore(PoolRegistry& pools) {
  const auto started = std::chrono::steady_clock::now();
  std::filesystem::create_directories(directory_);
  restore_snapshot(pools);
  restore_journal(pools);
  pools_ = &pools;
  metrics_.restored_pools = pools.list().size();
  metrics_.restore_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  metrics_.journal_size_bytes = file_->size();
  spdlog::info("journal {}: restored {} pools ({} commits replayed) in {:.1f} ms; fsync {}", directory_.string(),
               metrics_.restored_pools, metrics_.restored_commits, metrics_.restore_seconds * 1e3,
               options_.fsync == FsyncPolicy::Always        ? "always"
               : options_.fsync == FsyncPolicy::EverySecond ? "every " + std::to_string(options_.fsync_interval.count()) + " ms"
                                                           : "never");
  if (options_.fsync == FsyncPolicy::EverySecond) arm_sync_timer();
}

void Journal::restore_snapshot(PoolRegistry& pools) {
  const auto path = snapshot_path(directory_);
  const auto bytes = read_whole_file(path);
  if (!bytes) return;
  const auto refuse = [&](const std::string& why) {
    throw std::runtime_error("snapshot " + path.string() + " is corrupt: " + why +
                             "; refusing to start rather than serve wrong state");
  };
  pools::RecordReader reader(*bytes, FileKind::Snapshot);
  std::optional<std::uint32_t> declared_count;
  while (auto record = reader.next()) {
    if (declared_count) refuse("a record follows the end record");
    if (auto* state = std::get_if<pools::PoolState>(&*record)) {
      try {
        pools.restore(std::move(*state));
      } catch (const std::runtime_error& e) {
        refuse(e.what());
      }
    } else if (const auto* end = std::get_if<pools::SnapshotEnd>(&*record)) {
      declared_count = end->pool_count;
    } else {
      refuse("it holds a journal record");
    }
  }
  if (reader.problem()) refuse(*reader.problem());
  if (!declared_count) refuse("it has no end record (cut short)");
  if (*declared_count != pools.list().size()) {
    refuse("its end record counts " + std::to_string(*declared_count) + " pools, it holds " +
           std::to_string(pools.list().size()));
  }
}

void Journal::restore_journal(PoolRegistry& pools) {
  const auto path = journal_path(directory_);
  const auto bytes = read_whole_file(path);
  if (!bytes || bytes->size() < pools::kFileMagicSize) {
    // None yet, or a crash while the first header was written: nothing was recorded.
    start_empty_journal();
    return;
  }
  const auto refuse = [&](const std::string& why) {
    throw std::runtime_error("journal " + path.string() + " is corrupt: " + why + "; refusing to start");
  };
  pools::RecordReader reader(*bytes, FileKind::Journal);
  if (reader.problem()) refuse(*reader.problem());
  while (auto record = reader.next()) {
    try {
      if (const auto* created = std::get_if<pools::PoolCreated>(&*record)) {
        pools.replay(*created);
      } else if (const auto* commit = std::get_if<pools::CommitRecord>(&*record)) {
        const auto before = pools.find(commit->pool_id) ? pools.find(commit->pool_id)->version() : 0;
        pools.replay(*commit);
        if (pools.find(commit->pool_id)->version() != before) ++metrics_.restored_commits;
      } else {
        refuse("record before byte " + std::to_string(reader.good_bytes()) + " is a snapshot record");
      }
    } catch (const std::runtime_error& e) {
      refuse("record before byte " + std::to_string(reader.good_bytes()) + ": " + e.what());
    }
  }
  if (reader.problem()) {
    if (reader.good_record_after_problem()) {
      refuse(*reader.problem() + ", and good records follow it (damage in the middle, not a torn tail)");
    }
    const auto dropped = bytes->size() - reader.good_bytes();
    metrics_.journal_torn_bytes_dropped = dropped;
    spdlog::warn("journal {}: dropped a torn tail of {} bytes: {}", path.string(), dropped, *reader.problem());
    truncate_file(path, reader.good_bytes());
  }
  file_ = std::make_unique<AppendOnlyFile>(path);
}

void Journal::start_empty_journal() {
  const auto magic = pools::file_magic(FileKind::Journal);
  replace_file_durably(journal_path(directory_), magic);
  file_ = std::make_unique<AppendOnlyFile>(journal_path(directory_));
}

std::optional<protocol::Error> Journal::pool_created(const protocol::PoolInfo& info, std::string_view owner) {
  scratch_.clear();
  pools::append_record(pools::PoolCreated{info, std::string(owner)}, scratch_);
  return append(scratch_);
}

std::optional<protocol::Error> Journal::committed(const protocol::WriteBatch& batch, std::uint64_t version,
                                                  std::int64_t commit_time_ns) {
  scratch_.clear();
  pools::append_commit(batch.pool_id, version, commit_time_ns, batch.present_at_ns, batch.ranges, scratch_);
  return append(scratch_);
}

std::optional<protocol::Error> Journal::append(const protocol::Bytes& record) {
  if (!failure_ && closed_) failure_ = "the journal is closed";
  if (failure_) return protocol::Error{protocol::ErrorCode::Internal, "not recorded: " + *failure_};
  try {
    file_->append(record);
    ++metrics_.journal_records;
    metrics_.journal_bytes += record.size();
    metrics_.journal_unsynced_bytes += record.size();
    metrics_.journal_size_bytes = file_->size();
    if (options_.fsync == FsyncPolicy::Always) sync();
  } catch (const std::runtime_error& e) {
    // A record may be half written: the journal can only be trusted up to here, so
    // nothing more is acknowledged until an operator restarts the server.
    failure_ = std::string("journal write failed: ") + e.what();
    spdlog::error("{}; refusing every further allocation and commit", *failure_);
    return protocol::Error{protocol::ErrorCode::Internal, "not recorded: " + *failure_};
  }
  if (file_->size() > options_.journal_compact_bytes && !compaction_posted_) {
    // After this handler, so the commit being recorded is in the pools when they are snapshotted.
    compaction_posted_ = true;
    asio::post(io_, [this] {
      compaction_posted_ = false;
      if (!closed_ && !failure_) compact();
    });
  }
  return std::nullopt;
}

void Journal::sync() {
  if (metrics_.journal_unsynced_bytes == 0) return;
  file_->sync();
  ++metrics_.journal_fsyncs;
  metrics_.journal_unsynced_bytes = 0;
}

void Journal::arm_sync_timer() {
  sync_timer_.expires_after(options_.fsync_interval);
  sync_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || closed_) return;
    try {
      if (!failure_) sync();
    } catch (const std::runtime_error& e) {
      failure_ = std::string("journal fsync failed: ") + e.what();
      spdlog::error("{}; refusing every further allocation and commit", *failure_);
    }
    arm_sync_timer();
  });
}

void Journal::compact() {
  const auto started = std::chrono::steady_clock::now();
  try {
    protocol::Bytes snapshot;
    const auto magic = pools::file_magic(FileKind::Snapshot);
    snapshot.assign(magic.begin(), magic.end());
    const auto infos = pools_->list();
    for (const auto& info : infos) {
      const pools::Pool& pool = *pools_->find(info.pool_id);
      const auto versions = pool.element_versions();
      pools::append_record(
          pools::PoolState{info, pools_->owner(info.pool_id), pool.commit_time_ns(), pool.present_at_ns(),
                           protocol::Bytes(pool.data().begin(), pool.data().end()),
                           std::vector<std::uint64_t>(versions.begin(), versions.end())},
          snapshot);
    }
    pools::append_record(pools::SnapshotEnd{static_cast<std::uint32_t>(infos.size())}, snapshot);
    // Snapshot first: a crash between the two renames leaves the new snapshot and the
    // old journal, whose commits the restore then skips as already applied.
    sync();
    replace_file_durably(snapshot_path(directory_), snapshot);
    file_.reset();
    start_empty_journal();
    ++metrics_.journal_compactions;
    metrics_.journal_size_bytes = file_->size();
    spdlog::info("journal {}: compacted {} pools into a {} byte snapshot in {:.1f} ms", directory_.string(),
                 infos.size(), snapshot.size(),
                 std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
  } catch (const std::runtime_error& e) {
    failure_ = std::string("journal compaction failed: ") + e.what();
    spdlog::error("{}; refusing every further allocation and commit", *failure_);
  }
}

void Journal::close() {
  if (closed_) return;
  closed_ = true;
  sync_timer_.cancel();
  try {
    if (file_ && !failure_) sync();
  } catch (const std::runtime_error& e) {
    spdlog::error("journal fsync at shutdown failed: {}", e.what());
  }
}

}  // namespace aquapool::server
