#pragma once
// aquapool-bench accuracy: every accuracy knob the project has a reference for, run
// against it, as one report (accuracy_report.hpp) under --out: accuracy.csv, a Pareto
// plot per scene and accuracy.md. --quick runs each knob's cheapest meaningful sweep
// (under two minutes on the shared development machine at load 10); --doc also writes
// the page to a file with its plots and pictures in images/ beside it, which is how
// docs/ACCURACY.md is regenerated.
// The sync-mode and journal rows start aquapoold, the animator and render nodes from
// this binary's directory; knobs without a reference yet are listed in the report.

#include <filesystem>

#include "bench/harness/command.hpp"

namespace aquapool::bench::accuracy {

struct AccuracyOptions {
  bool quick = false;
  std::filesystem::path out_dir = "out/accuracy";
  std::filesystem::path doc;  // empty: no page outside --out
};

int run_accuracy_bench(const AccuracyOptions& options);

// `aquapool-bench accuracy`: adds the subcommand and its options to `app`.
harness::Command add_accuracy_command(CLI::App& app);

}  // namespace aquapool::bench::accuracy
