// thresholds_report_test.cpp: the thresholds job (studies/thresholds.h) and its table
// (app/thresholds_report.h thresholds_csv) against the committed results.
#include "app/thresholds_report.h"

#include <gtest/gtest.h>

#include <cmath>

#include "app/io.h"
#include "core/text.h"
#include "tests/test_support.h"

namespace paa {
namespace {

// The default study (`paa thresholds studies/thresholds_default.toml`, 50 cells, well under a
// second) rerun as a job agrees with its committed table results/studies/thresholds/
// thresholds.csv cell by cell: the same status and hysteresis, the force within the
// golden-section tolerance and the peak deceleration within kDecelerationTolerance.
TEST(ThresholdsReport, DefaultStudyMatchesTheCommittedTable) {
  const ThresholdsSpec spec =
      read_thresholds(testing::source_path("studies/thresholds_default.toml").string());
  const ThresholdsResult result = run_thresholds(spec, JobContext{});
  const std::vector<std::string> ours = text_lines(thresholds_csv(result));
  const std::vector<std::string> committed = text_lines(
      read_file(testing::source_path("results/studies/thresholds/thresholds.csv").string()));
  ASSERT_EQ(ours.size(), committed.size());
  // The header: the same columns as the committed one (compared without their units, so that a
  // table written before the units were put in the header compares too), each with its unit.
  std::vector<std::string> oh, ch;
  ASSERT_TRUE(split_csv_line(ours[0], &oh) && split_csv_line(committed[0], &ch));
  ASSERT_EQ(oh.size(), ch.size());
  for (size_t i = 0; i < oh.size(); ++i) {
    const auto bare = [](const std::string& h) { return h.substr(0, h.find(" [")); };
    EXPECT_EQ(bare(oh[i]), bare(ch[i]));
    if (oh[i] != "status") EXPECT_EQ(oh[i].back(), ']') << oh[i] << ": a column without its unit";
  }
  // [-] relative: the objective carries integration noise of ~1e-7 relative at the study's
  // rtol 1e-8, and a refinement that ends elsewhere within the 0.5 N bracket changes the peak by
  // far less than 1e-4 of it on a tooth (the teeth are some 10 N wide; thresholds.h).
  constexpr double kDecelerationTolerance = 1e-4;
  for (size_t i = 1; i < committed.size(); ++i) {
    std::vector<std::string> o, c;
    ASSERT_TRUE(split_csv_line(ours[i], &o) && split_csv_line(committed[i], &c));
    ASSERT_EQ(o.size(), c.size());
    EXPECT_EQ(o[0], c[0]);                  // mass
    EXPECT_EQ(o[1], c[1]);                  // speed
    EXPECT_EQ(o[4], c[4]) << committed[i];  // status
    if (c[4] != "ok") continue;
    EXPECT_EQ(o[6], c[6]) << committed[i];  // hysteresis
    EXPECT_NEAR(std::stod(o[5]), std::stod(c[5]), spec.search.refine_tolerance) << committed[i];
    EXPECT_NEAR(std::stod(o[7]), std::stod(c[7]), kDecelerationTolerance * std::stod(c[7]))
        << committed[i];
    EXPECT_LE(std::stod(o[8]), spec.search.stroke_limit);  // stroke_used within the limit
  }
}

}  // namespace
}  // namespace paa
