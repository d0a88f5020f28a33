// The accuracy page as a function of its rows: a section per scene in the order the
// rows give, the default in bold, the plot under the image folder asked for, and the
// knobs not yet covered listed.

#include "bench/accuracy/accuracy_report.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace aquapool::bench::accuracy {
namespace {

const std::vector<AccuracyRow> kRows{
    {"lit-object", "sh9", "sh9-w64", 5.2, 26.2, "% mean relative error", "brute force", false},
    {"lit-object", "none", "no journal", 0.000051, std::numeric_limits<double>::infinity(), "%", "brute force", false},
    {"snow", "paired normals x cell size", "paired 0.25 m", 0.22, 0.068, "deg", "exact normals", true},
    {"lit-object", "error budget", "max_error 0.010", 10.6, 0.806, "% mean relative error", "brute force", true},
};

TEST(AccuracyReportTest, PageHasASectionPerSceneWithTheDefaultInBold) {
  ReportContext context;
  context.command = "aquapool-bench accuracy --quick --out DIR";
  context.load = "load 1.0";
  context.image_dir = "images/";
  context.not_covered = {"sync mode: needs a room"};
  context.scene_load = {{"snow", "0.42"}};
  const std::string md = accuracy_markdown(kRows, context);
  const auto lit = md.find("## lit-object"), snow = md.find("## snow");
  ASSERT_NE(lit, std::string::npos);
  ASSERT_NE(snow, std::string::npos);
  EXPECT_LT(lit, snow);
  EXPECT_NE(md.find("| error budget | **max_error 0.010** | 10.6 | 0.806 | default |"), std::string::npos) << md;
  EXPECT_NE(md.find("| sh9 | sh9-w64 | 5.20 | 26.2 |  |"), std::string::npos) << md;
  // A nanosecond cost in two significant digits, an unbounded error as "all".
  EXPECT_NE(md.find("| none | no journal | 5.1e-05 | all |  |"), std::string::npos) << md;
  EXPECT_NE(md.find("(images/accuracy-snow.png)"), std::string::npos);
  EXPECT_NE(md.find("## Not yet in this report\n\n- sync mode: needs a room"), std::string::npos);
  EXPECT_NE(md.find("load 1.0"), std::string::npos);
  // Each scene's own load beside its times, where one was recorded.
  EXPECT_NE(md.find("exact normals. 1-minute load when these rows were done: 0.42.\n"), std::string::npos) << md;
  EXPECT_EQ(md.find("brute force. 1-minute load"), std::string::npos) << md;
  EXPECT_EQ(scenes_of(kRows), (std::vector<std::string>{"lit-object", "snow"}));
}

TEST(AccuracyReportTest, PicturesStandSideBySideUnderTheirCaptionBeforeTheNotYetList) {
  ReportContext context;
  context.image_dir = "images/";
  context.not_covered = {"sync mode: needs a room"};
  context.pictures = {{"uniform", "u.png"}, {"paper", "p.png"}};
  context.picture_caption = "Two patterns.";
  const std::string md = accuracy_markdown(kRows, context);
  const auto pictures = md.find("## Pictures\n\nTwo patterns.\n\n| uniform | paper |\n| --- | --- |\n"
                                "| ![uniform](images/u.png) | ![paper](images/p.png) |\n");
  ASSERT_NE(pictures, std::string::npos) << md;
  EXPECT_LT(pictures, md.find("## Not yet in this report"));
}

}  // namespace
}  // namespace aquapool::bench::accuracy
