#pragma once
// Writes the accuracy report: accuracy.csv (every row), one Pareto plot per scene
// (time against error, a line per knob, the default marked) and accuracy.md, the page
// docs/ACCURACY.md is regenerated from. The markdown is a pure function of the rows, so
// it reads the same whoever runs the bench; the host's load and the command that
// produced it are stated in it because the times are not deterministic.

#include <map>
#include <string>
#include <vector>

#include "bench/accuracy/accuracy_row.hpp"
#include "bench/harness/report.hpp"

namespace aquapool::bench::accuracy {

// A picture the page shows: its title and its PNG's file name (beside the plots).
struct Picture {
  std::string title, file;
};

struct ReportContext {
  std::string command;  // how the rows were produced, e.g. "aquapool-bench accuracy --quick"
  std::string load;     // the host's load average when the run started and ended
  std::string image_dir;  // where the page finds the plots, relative to it ("" or "images/")
  std::vector<std::string> not_covered;  // knobs of the issue not yet in the report, with why
  std::map<std::string, std::string> scene_load;  // each scene's 1-minute load when its rows were done
  std::vector<Picture> pictures;  // side by side in one table, under `picture_caption`
  std::string picture_caption;
};

// The distinct scenes of the rows, in the order they first appear.
std::vector<std::string> scenes_of(const std::vector<AccuracyRow>& rows);

// "accuracy-<scene>.png"
std::string plot_name(const std::string& scene);

std::string accuracy_markdown(const std::vector<AccuracyRow>& rows, const ReportContext& context);

// accuracy.csv, the plots and accuracy.md under report.out_dir().
void write_accuracy_report(const std::vector<AccuracyRow>& rows, const ReportContext& context, harness::Report& report);

}  // namespace aquapool::bench::accuracy
