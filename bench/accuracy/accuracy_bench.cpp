#include "bench/accuracy/accuracy_bench.hpp"

#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench/accuracy/accuracy_report.hpp"
#include "bench/accuracy/cluster_knobs.hpp"
#include "bench/accuracy/irradiance_knobs.hpp"
#include "bench/accuracy/pattern_pictures.hpp"
#include "bench/accuracy/scene_knobs.hpp"
#include "bench/accuracy/tracking_knobs.hpp"
#include "bench/harness/common_options.hpp"
#include "bench/harness/load_average.hpp"
#include "bench/harness/report.hpp"
#include "client/data_files.hpp"

namespace aquapool::bench::accuracy {

namespace {

// The knobs of issue 19 this report does not measure yet, and why.
const std::vector<std::string> kNotCovered{
    "the lit object's frame time with its background, and the frame time of curvilinear and PN levels: "
    "`aquapool-bench ibl` (`ibl_frames.csv`), a GL frame rate rather than a knob with a reference; the curvilinear "
    "rows time the refinement only",
    "the IBL paper's point light against image-based lighting and the model turned (figs 5–6) have no reference "
    "to give them a row: they are pictures in [LIGHTING.md](LIGHTING.md); the droplet paper's vertical wall is "
    "rows here and a picture beside the 30° tilt in [DROPLET.md](DROPLET.md)",
};

// What the pattern pictures show (looked at when they were first drawn).
constexpr const char* kPictureCaption =
    "The snow paper's figures 2–4 redone: the road after ten simulated minutes of snowfall, seen close, with face "
    "normals (the one method that sees the triangulation) at 0.5 m cells, once per pattern (the scene variants "
    "`snow-pattern-*.json` beside the report; the flakes in the air drawn 1 mm so they do not hide the surface). "
    "Uniform's shading is smooth blotches stretched along one diagonal; alternating's line up along the rows as a "
    "ripple; the paper's are broken up with no one direction. At this size the differences are subtle; the "
    "snow-triangulation rows put a number on the straight creases.";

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

void copy_images(const std::vector<AccuracyRow>& rows, const std::vector<Picture>& pictures,
                 const std::filesystem::path& from, const std::filesystem::path& to) {
  std::filesystem::create_directories(to);
  std::vector<std::string> files;
  for (const auto& scene : scenes_of(rows)) files.push_back(plot_name(scene));
  for (const auto& picture : pictures) files.push_back(picture.file);
  for (const auto& file : files) {
    if (std::filesystem::exists(from / file)) {
      std::filesystem::copy_file(from / file, to / file, std::filesystem::copy_options::overwrite_existing);
    }
  }
}

}  // namespace

int run_accuracy_bench(const AccuracyOptions& o) {
  harness::Report report(o.out_dir, std::cout);
  const std::string load_before = harness::load_average();
  std::vector<AccuracyRow> rows;
  ReportContext context;
  // Each scene's rows with the load they were measured at, since the times depend on it.
  const auto append = [&rows, &context](std::vector<AccuracyRow> more) {
    const std::string load = harness::load_average();
    for (const auto& scene : scenes_of(more)) context.scene_load[scene] = load;
    rows.insert(rows.end(), more.begin(), more.end());
  };

  IrradianceKnobOptions irradiance;
  irradiance.widths = o.quick ? std::vector<std::uint32_t>{64} : std::vector<std::uint32_t>{32, 64, 128};
  // Monte Carlo at 64-1024 samples, at the quick run's one width: about 13 s of it at load 8.
  irradiance.monte_carlo = true;
  append(irradiance_rows(irradiance));
  append(snow_rows(o.quick ? std::vector<double>{0.5, 0.25, 0.1} : std::vector<double>{0.5, 0.25, 0.1, 0.05}));
  append(triangulation_rows());
  append(flake_rows(o.quick ? std::vector<std::uint32_t>{1000, 4000, 16000}
                            : std::vector<std::uint32_t>{1000, 4000, 16000, 64000},
                    o.quick ? 3000 : 6000));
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

  TrackingKnobOptions tracking;
  tracking.config = client::data_file("deploy/aqua-room.json");
  tracking.horizons_ms = o.quick ? std::vector<double>{0, 20, 50, 100} : std::vector<double>{0, 10, 20, 35, 50, 75, 100, 150};
  tracking.walk_seconds = o.quick ? 20 : 120;
  append(tracking_rows(tracking));
  // --quick: Test B at 30 Hz with a few grabs per mode, marked quick in each row.
  append(sync_mode_rows({.scene = client::data_file("scenes/fan.json"), .work_dir = o.out_dir / "sync-runs",
                         .grabs = o.quick ? 40u : 200u, .quick = o.quick}));
  append(journal_rows({.work_dir = o.out_dir / "journal-work", .commits = o.quick ? 300u : 2000u,
                       .warmup_commits = o.quick ? 30u : 100u}));

  context.pictures = render_pattern_pictures(client::data_file("scenes/snow.json"), o.out_dir);
  context.picture_caption = kPictureCaption;
  context.command = std::string("aquapool-bench accuracy") + (o.quick ? " --quick" : "") + " --out DIR";
  context.load = "1-minute load " + load_before + " at the start, " + harness::load_average() + " at the end";
  context.not_covered = kNotCovered;
  write_accuracy_report(rows, context, report);
  if (!o.doc.empty()) {
    context.image_dir = "images/";
    std::ofstream page(o.doc);
    page << accuracy_markdown(rows, context);
    if (!page) throw std::runtime_error(o.doc.string() + ": cannot write");
    copy_images(rows, context.pictures, o.out_dir, o.doc.parent_path() / "images");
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
