#include "bench/accuracy/accuracy_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "bench/harness/table.hpp"

namespace aquapool::bench::accuracy {

namespace {

using harness::fixed;

// Enough digits to tell 0.004 % from 0.04 %, without printing noise.
std::string number(double v) {
  if (v == 0) return "0";
  if (std::isinf(v)) return v > 0 ? "all" : "-all";
  const double magnitude = std::abs(v);
  if (magnitude < 0.001) {
    std::ostringstream small;
    small << std::setprecision(2) << v;  // 5.1e-05: a nanosecond cost stays readable in ms
    return small.str();
  }
  return fixed(v, magnitude >= 100 ? 0 : magnitude >= 10 ? 1 : magnitude >= 1 ? 2 : magnitude >= 0.1 ? 3 : 4);
}

std::string knob_of(const std::vector<AccuracyRow>& rows, const std::string& scene, std::string AccuracyRow::*field) {
  for (const auto& r : rows) {
    if (r.scene == scene) return r.*field;
  }
  return "";
}

}  // namespace

std::vector<std::string> scenes_of(const std::vector<AccuracyRow>& rows) {
  std::vector<std::string> scenes;
  for (const auto& r : rows) {
    if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
  }
  return scenes;
}

std::string plot_name(const std::string& scene) { return "accuracy-" + scene + ".png"; }

std::string accuracy_markdown(const std::vector<AccuracyRow>& rows, const ReportContext& context) {
  std::ostringstream md;
  md << "# What accuracy costs\n\n"
     << "Every accuracy knob the report covers, per scene: what each setting costs in time and how far it is from\n"
     << "the knob's reference, with the shipped scene's setting in **bold**. This page is generated:\n"
     << "`" << context.command << "` writes it as `accuracy.md` with `accuracy.csv` (columns `scene, knob, setting,\n"
     << "time_ms, error, error_unit, reference, is_default`) and one plot per scene beside it.\n\n"
     << "Errors are deterministic. Times are medians on the machine that ran it, " << context.load
     << "; a time counts only from a run started at a load under 1 with nothing else running.\n";
  for (const auto& scene : scenes_of(rows)) {
    md << "\n## " << scene << "\n\n"
       << "Error: " << knob_of(rows, scene, &AccuracyRow::error_unit) << ". Reference and time: "
       << knob_of(rows, scene, &AccuracyRow::reference) << "."
       << (context.scene_load.contains(scene) ? " 1-minute load when these rows were done: " + context.scene_load.at(scene) + "." : "")
       << "\n\n"
       << "| knob | setting | time ms | error | default |\n| --- | --- | --- | --- | --- |\n";
    for (const auto& r : rows) {
      if (r.scene != scene) continue;
      const std::string bold = r.is_default ? "**" : "";
      md << "| " << r.knob << " | " << bold << r.setting << bold << " | " << number(r.time_ms) << " | " << number(r.error)
         << " | " << (r.is_default ? "default" : "") << " |\n";
    }
    md << "\n![" << scene << ": time against error](" << context.image_dir << plot_name(scene) << ")\n\n"
       << "A line per knob, left to right by time; the default is the separate point. A setting with no error (the\n"
       << "reference itself, or none measured: 0 grabs out of sync, nothing a crash loses) is drawn at the bottom,\n"
       << "a tenth of the scene's smallest error, as a log axis has no 0; an unbounded one (all) is not drawn.\n";
  }
  if (!context.pictures.empty()) {
    md << "\n## Pictures\n\n" << context.picture_caption << "\n\n|";
    for (const auto& p : context.pictures) md << " " << p.title << " |";
    md << "\n|";
    for (std::size_t i = 0; i < context.pictures.size(); ++i) md << " --- |";
    md << "\n|";
    for (const auto& p : context.pictures) md << " ![" << p.title << "](" << context.image_dir << p.file << ") |";
    md << "\n";
  }
  if (!context.not_covered.empty()) {
    md << "\n## Not yet in this report\n\n";
    for (const auto& line : context.not_covered) md << "- " << line << "\n";
  }
  return md.str();
}

void write_accuracy_report(const std::vector<AccuracyRow>& rows, const ReportContext& context, harness::Report& report) {
  harness::Table table({"scene", "knob", "setting", "time_ms", "error", "error_unit", "reference", "is_default"});
  for (const auto& r : rows) {
    table.add_row({r.scene, r.knob, r.setting, number(r.time_ms), number(r.error), r.error_unit, r.reference,
                   r.is_default ? "1" : "0"});
  }
  report.csv(table, "accuracy.csv");
  for (const auto& scene : scenes_of(rows)) {
    std::map<std::string, harness::Series> by_knob;
    harness::Series chosen{"default", {}, {}};
    // A log axis has no 0: no error is drawn a decade below the smallest one there is.
    double smallest = std::numeric_limits<double>::infinity();
    for (const auto& r : rows) {
      if (r.scene == scene && r.error > 0 && std::isfinite(r.error)) smallest = std::min(smallest, r.error);
    }
    const double floor = std::isfinite(smallest) ? smallest / 10 : 1;
    for (const auto& r : rows) {
      // An unbounded error ("all") has no place on the axis.
      if (r.scene != scene || !(r.error >= 0) || !std::isfinite(r.error) || !(r.time_ms > 0)) continue;
      const double error = r.error > 0 ? r.error : floor;
      harness::Series& s = by_knob[r.knob];
      s.title = r.knob;
      s.x.push_back(r.time_ms);
      s.y.push_back(error);
      if (r.is_default) {
        chosen.x.push_back(r.time_ms);
        chosen.y.push_back(error);
      }
    }
    std::vector<harness::Series> series;
    for (auto& [knob, s] : by_knob) {
      // Left to right, so a knob's line reads "more time buys ...".
      std::vector<std::size_t> order(s.x.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
      harness::Series sorted{s.title, {}, {}};
      for (std::size_t i : order) {
        sorted.x.push_back(s.x[i]);
        sorted.y.push_back(s.y[i]);
      }
      series.push_back(std::move(sorted));
    }
    series.push_back(chosen);
    report.plot(plot_name(scene),
                {.title = scene + ": time against error (default marked)",
                 .x_label = "time, ms",
                 .y_label = "error, " + knob_of(rows, scene, &AccuracyRow::error_unit),
                 .log_x = true,
                 .log_y = true},
                series);
  }
  std::ofstream out(report.out_dir() / "accuracy.md");
  out << accuracy_markdown(rows, context);
  if (!out) throw std::runtime_error((report.out_dir() / "accuracy.md").string() + ": cannot write");
}

}  // namespace aquapool::bench::accuracy
