// The accuracy page as a function of its rows: a section per scene in the order the
// rows give, the default in bold, the plot under the image folder asked for, and the
// knobs not yet covered listed.

#include "bench/accuracy/accuracy_report.hpp"

#include <gtest/gtest.h>

#include <string>

namespace aquapool::bench::accuracy {
namespace {

const std::vector<AccuracyRow> kRows{
    {"lit-object", "sh9", "sh9-w64", 5.2, 26.2, "% mean relative error", "brute force", false},
    {"snow", "paired normals x cell size", "paired 0.25 m", 0.22, 0.068, "deg", "exact normals", true},
    {"lit-object", "error budget", "max_error 0.010", 10.6, 0.806, "% mean relative error", "brute force", true},
};

TEST(AccuracyReportTest, PageHasASectionPerSceneWithTheDefaultInBold) {
  ReportContext context{"aquapool-bench accuracy --quick --out DIR", "load 1.0", "images/", {"sync mode: needs a room"}};
  const std::string md = accuracy_markdown(kRows, context);
  const auto lit = md.find("## lit-object"), snow = md.find("## snow");
  ASSERT_NE(lit, std::string::npos);
  ASSERT_NE(snow, std::string::npos);
  EXPECT_LT(lit, snow);
  EXPECT_NE(md.find("| error budget | **max_error 0.010** | 10.6 | 0.806 | default |"), std::string::npos) << md;
  EXPECT_NE(md.find("| sh9 | sh9-w64 | 5.20 | 26.2 |  |"), std::string::npos) << md;
  EXPECT_NE(md.find("(images/accuracy-snow.png)"), std::string::npos);
  EXPECT_NE(md.find("## Not yet in this report\n\n- sync mode: needs a room"), std::string::npos);
  EXPECT_NE(md.find("load 1.0"), std::string::npos);
  EXPECT_EQ(scenes_of(kRows), (std::vector<std::string>{"lit-object", "snow"}));
}

}  // namespace
}  // namespace aquapool::bench::accuracy
