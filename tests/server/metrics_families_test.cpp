// A daemon's samples as Prometheus families (server/metrics_exporter.hpp): one family a
// base name, its labels parsed, counter or gauge kept; a malformed label refused by name.
#include <gtest/gtest.h>
#include <prometheus/metric_family.h>

#include "server/metrics_exporter.hpp"

namespace aquapool::server {
namespace {

TEST(MetricFamiliesTest, SamplesOfOneNameAreOneFamilyWithTheirLabels) {
  const std::vector<Metrics::Sample> samples = {
      {"aquapool_commits_total", 12, true, "commits applied"},
      {"aquapool_errors_total{code=\"index_out_of_range\"}", 2, true, "errors sent"},
      {"aquapool_errors_total{code=\"auth_failed\"}", 1, true, "errors sent"},
      {"aquapool_agent_process_up{name=\"wall-1\",host=\"h1\"}", 1, false, "1 while it runs"},
  };
  const auto families = metric_families(samples);
  ASSERT_EQ(families.size(), 3u);
  EXPECT_EQ(families[0].name, "aquapool_commits_total");
  EXPECT_EQ(families[0].type, prometheus::MetricType::Counter);
  EXPECT_EQ(families[0].metric.at(0).counter.value, 12);
  ASSERT_EQ(families[1].metric.size(), 2u);
  EXPECT_EQ(families[1].metric[1].label.at(0).name, "code");
  EXPECT_EQ(families[1].metric[1].label.at(0).value, "auth_failed");
  EXPECT_EQ(families[2].type, prometheus::MetricType::Gauge);
  ASSERT_EQ(families[2].metric.at(0).label.size(), 2u);
  EXPECT_EQ(families[2].metric[0].label[1].name, "host");
  EXPECT_EQ(families[2].metric[0].label[1].value, "h1");
  EXPECT_EQ(families[2].metric[0].gauge.value, 1);
}

TEST(MetricFamiliesTest, AMalformedLabelIsRefusedNamingTheSample) {
  for (const char* name : {"m{code=\"x\"", "m{code}", "m{=\"x\"}", "m{code=\"x}"}) {
    try {
      (void)metric_families({{name, 1, true, "h"}});
      ADD_FAILURE() << "accepted " << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("metric ") + name), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aquapool::server
