// force_ref_scan_report_test.cpp: app/force_ref_scan_report.h writes every file of a scan, one
// CSV row per run, and the report's verdict counts the runs the scan checked.
#include "app/force_ref_scan_report.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "app/io.h"
#include "core/text.h"
#include "core/version.h"
#include "tests/test_support.h"

namespace paa {
namespace {

TEST(ForceRefScanReport, WritesItsFiles) {
  DesignProblem p = ideal_relay_design_problem();
  p.speeds = {3.0};
  ForceRefScanSettings s;
  s.full_points = 10;
  s.window_points = 10;
  s.margins_per_decade = 1;
  s.hysteresis_check = {10.0};
  const ForceRefScan scan = run_force_ref_scan(p, s);
  const std::filesystem::path dir = testing::fresh_dir();
  EXPECT_TRUE(write_force_ref_scan(scan, dir.string(), {false, "test"}).empty());
  for (const char* f : {"force_ref_scan.csv", "force_ref_scan_full.csv",
                        "force_ref_scan_boundary.csv", "force_ref_scan.md"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  EXPECT_EQ(text_lines(read_file((dir / "force_ref_scan.csv").string())).size(),
            scan.runs.size() + 1);
  ASSERT_EQ(scan.checks.size(), 1u);
  const long inconsistent = scan.checks[0].inconsistent_fast + scan.checks[0].inconsistent_cvode;
  const std::string md = read_file((dir / "force_ref_scan.md").string());
  EXPECT_NE(md.find("Written by `test`"), std::string::npos) << md;
  EXPECT_NE(md.find("Inconsistent runs in all: " + std::to_string(inconsistent) + "."),
            std::string::npos)
      << md;
  // Every CSV column with numbers carries its unit, "name [unit]" (the text columns do not).
  for (const char* f :
       {"force_ref_scan.csv", "force_ref_scan_full.csv", "force_ref_scan_boundary.csv"}) {
    std::vector<std::string> header;
    ASSERT_TRUE(split_csv_line(text_lines(read_file((dir / f).string())).at(0), &header)) << f;
    for (const std::string& h : header) {
      if (h == "series" || h == "path" || h == "outcome") continue;
      EXPECT_TRUE(h.size() > 3 && h.find(" [") != std::string::npos && h.back() == ']')
          << f << ": " << h;
    }
  }
  EXPECT_EQ(testing::csv_columns_without_unit(dir), std::vector<std::string>{});
  // Issue 13 section 3: the report opens with its provenance (the built-in problem: no input
  // hash; the scan is deterministic: no seed).
  EXPECT_NE(md.find("Made by paa " + version_number() + " (commit " + build_commit()),
            std::string::npos)
      << md.substr(0, 400);
}

}  // namespace
}  // namespace paa
