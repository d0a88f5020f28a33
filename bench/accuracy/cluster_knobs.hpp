#pragma once
// The knobs that need running processes: the sync mode (commit-to-present latency
// against the share of grabs where the displays differ: the coherence bench's Test B,
// bench/coherence/run.hpp) and the journal's fsync policy (commit latency against the
// commits a machine crash can lose: the journal bench's writer, bench/faults).

#include <cstdint>
#include <filesystem>
#include <vector>

#include "bench/accuracy/accuracy_row.hpp"

namespace aquapool::bench::accuracy {

struct SyncKnobOptions {
  std::filesystem::path scene;    // scenes/fan.json
  std::filesystem::path work_dir;  // the children's logs
  std::uint32_t grabs = 200;
  bool quick = false;              // says so in each row's setting
};

std::vector<AccuracyRow> sync_mode_rows(const SyncKnobOptions& options);

struct JournalKnobOptions {
  std::filesystem::path work_dir;  // the journals: on the disk being measured, not tmpfs
  std::uint32_t commits = 2000;
  std::uint32_t warmup_commits = 100;
};

std::vector<AccuracyRow> journal_rows(const JournalKnobOptions& options);

// How long a `write(2)` that was never fsynced may wait in the page cache before the
// kernel writes it back: vm.dirty_expire_centisecs plus one vm.dirty_writeback_centisecs
// period, in seconds; Linux's defaults (30 s + 5 s) where /proc cannot be read.
double kernel_writeback_bound_seconds(const std::filesystem::path& proc_vm = "/proc/sys/vm");

}  // namespace aquapool::bench::accuracy
