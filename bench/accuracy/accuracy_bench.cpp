#include "bench/accuracy/accuracy_bench.hpp"

#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench/accuracy/accuracy_report.hpp"
#include "bench/accuracy/irradiance_knobs.hpp"
#include "bench/accuracy/scene_knobs.hpp"
#include "bench/harness/common_options.hpp"
#include "bench/harness/load_average.hpp"
#include "bench/harness/report.hpp"
#include "client/data_files.hpp"

namespace aquapool::bench::accuracy {

namespace {

// The knobs of issue 19 this report does not measure yet, and why.
const std::vector<std::string> kNotCovered{
    "snow flake count: it costs frame time (`aquapool-bench snow`, `snow-flakes.csv`) but has no reference to "
    "measure an error against",
    "head-tracking prediction × horizon: `aquapool-bench tracking` measures it with a running room; its error "
    "against a constant-velocity head path is not yet a core this report can call",
    "sync mode (latency against out-of-sync) and journal fsync policy (commit latency against what a crash can "
    "lose): both need a running aquapoold and nodes (`aquapool-bench coherence`, `aquapool-bench journal`)",
    "PN triangles against the curvilinear patch, and f3 against f1/f2: not built yet",
    "the snow paper's triangulation patterns side by side with a measure of their straight-line artefacts (figs "
    "2–4): the patterns are rows here, measured by their normals' error, not yet by the artefacts; the IBL paper's "
    "point light and turned model (figs 5–6) are pictures in docs/LIGHTING.md, with no reference to give them a row; "
    "the droplet paper's vertical wall is here as rows, its picture in docs/DROPLET.md",
    "the lit object's frame time with its background: `aquapool-bench ibl` (`ibl_frames.csv`), a GL frame rate "
    "rather than a knob with a reference",
};

// scenes/droplet.json with its surface turned vertical and the view in front of it,
// beside the report (aquapool-render draws it as it is).
std::filesystem::path write_vertical_wall(const std::filesystem::path& scene, const std::filesystem::path& out_dir) {
  std::ifstream in(scene);
  nlohmann::json j = nlohmann::json::parse(in);
  for (auto& object : j.at("objects")) {
    if (object.at("type") == "bump_surface") object["tilt_deg"] = 90;
  }
  j["view"]["eye"] = {0, 0, 2.0};
  const auto path = out_dir / "droplet-vertical-wall.json";
  std::ofstream(path) << j.dump(2) << "\n";
  return path;
}

void copy_plots(const std::vector<AccuracyRow>& rows, const std::filesystem::path& from, const std::filesystem::path& to) {
  std::filesystem::create_directories(to);
  for (const auto& scene : scenes_of(rows)) {
    const auto png = from / plot_name(scene);
    if (std::filesystem::exists(png)) {
      std::filesystem::copy_file(png, to / plot_name(scene), std::filesystem::copy_options::overwrite_existing);
    }
  }
}

}  // namespace

int run_accuracy_bench(const AccuracyOptions& o) {
  harness::Report report(o.out_dir, std::cout);
  const std::string load_before = harness::load_average();
  std::vector<AccuracyRow> rows;
  const auto append = [&rows](std::vector<AccuracyRow> more) { rows.insert(rows.end(), more.begin(), more.end()); };

  IrradianceKnobOptions irradiance;
  irradiance.widths = o.quick ? std::vector<std::uint32_t>{64} : std::vector<std::uint32_t>{32, 64, 128};
  irradiance.monte_carlo = !o.quick;
  append(irradiance_rows(irradiance));
  append(snow_rows(o.quick ? std::vector<double>{0.5, 0.25, 0.1} : std::vector<double>{0.5, 0.25, 0.1, 0.05}));
  scenes::DropletBenchOptions droplet;
  droplet.scene = client::data_file("scenes/droplet.json").string();
  if (o.quick) {
    droplet.paths = 50;
    droplet.path_ticks = 150;
    droplet.repeats = 3;
    droplet.timing_ticks = 5;
  }
  append(droplet_rows(droplet, "droplet", /*with_default=*/true));
  // The droplet paper's other case: the same wall vertical (the scene tilts it 30°).
  droplet.scene = write_vertical_wall(droplet.scene, o.out_dir).string();
  append(droplet_rows(droplet, "droplet-vertical-wall", /*with_default=*/false));
  append(curvilinear_rows(o.quick ? 3 : 4));

  ReportContext context;
  context.command = std::string("aquapool-bench accuracy") + (o.quick ? " --quick" : "") + " --out DIR";
  context.load = "1-minute load " + load_before + " at the start, " + harness::load_average() + " at the end";
  context.not_covered = kNotCovered;
  write_accuracy_report(rows, context, report);
  if (!o.doc.empty()) {
    context.image_dir = "images/";
    std::ofstream page(o.doc);
    page << accuracy_markdown(rows, context);
    if (!page) throw std::runtime_error(o.doc.string() + ": cannot write");
    copy_plots(rows, o.out_dir, o.doc.parent_path() / "images");
    std::cout << "wrote " << o.doc.string() << " and its plots in " << (o.doc.parent_path() / "images").string() << "\n";
  }
  report.print_written();
  return 0;
}

harness::Command add_accuracy_command(CLI::App& app) {
  const auto options = std::make_shared<AccuracyOptions>();
  auto* command = app.add_subcommand("accuracy", "every accuracy knob against its reference: CSV, Pareto plots, accuracy.md");
  command->add_flag("--quick", options->quick, "each knob's cheapest meaningful sweep");
  command->add_option("--doc", options->doc, "also write the page here, plots in images/ beside it (docs/ACCURACY.md)");
  harness::add_out_option(*command, options->out_dir, "where accuracy.csv, the plots and accuracy.md go");
  return {command, [options] { return run_accuracy_bench(*options); }};
}

}  // namespace aquapool::bench::accuracy
