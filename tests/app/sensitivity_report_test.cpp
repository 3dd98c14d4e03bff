// sensitivity_report_test.cpp: the sensitivity job (studies/sensitivity.h) and its local.csv
// (app/sensitivity_report.h) against its committed
// results (results/studies/sensitivity/local.csv, `paa sensitivity
// studies/sensitivity_default.toml`): the local tables of the default study, rerun without the
// global part, agree entry by entry; and its physics: valve_area and discharge_coefficient enter
// only as C_d A_v (MODEL.md eq 20), so their rows are equal.
#include "app/sensitivity_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "app/sensitivity_report.h"
#include "core/text.h"
#include "studies/io.h"
#include "tests/test_support.h"

namespace paa {
namespace {

// local.csv as (test, figure, parameter, method) -> cells.
std::map<std::string, std::vector<std::string>> read_local(const std::string& text) {
  std::map<std::string, std::vector<std::string>> rows;
  const std::vector<std::string> lines = text_lines(text);
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> c;
    EXPECT_TRUE(split_csv_line(lines[i], &c)) << lines[i];
    if (c.size() != 10) continue;
    rows[c[0] + "/" + c[1] + "/" + c[2] + "/" + c[5]] = c;
  }
  return rows;
}

// [-] a normalised sensitivity's tolerance between builds: the figures carry integration noise of
// ~1e-9 relative at rtol 1e-10, which the difference with h = 1e-3 lifts to ~1e-6 (header of
// studies/sensitivity.h); ten times that.
constexpr double kLocalTolerance = 1e-5;

TEST(Sensitivity, LocalTablesOfTheDefaultStudyMatchTheCommittedResults) {
  SensitivitySpec spec =
      read_sensitivity(testing::source_path("studies/sensitivity_default.toml").string());
  spec.global = false;  // the local tables only (the global ones: several minutes of CPU)
  const SensitivityResult result = run_sensitivity(spec, JobContext{});
  const auto dir = testing::fresh_dir();
  write_sensitivity(result, dir.string());
  const auto ours = read_local(read_file((dir / "local.csv").string()));
  const auto committed =
      read_local(read_file(testing::source_path("results/studies/sensitivity/local.csv").string()));
  ASSERT_GE(committed.size(), 40u);  // 27 impact + 2 x 7 sine open + 9 sine relay rows
  ASSERT_EQ(ours.size(), committed.size());
  for (const auto& [key, c] : committed) {
    const auto it = ours.find(key);
    ASSERT_NE(it, ours.end()) << key;
    const std::vector<std::string>& o = it->second;
    EXPECT_EQ(o[3], c[3]) << key;  // the parameter's value at the design point
    EXPECT_EQ(o[6], c[6]) << key;  // smooth
    if (c[4].empty()) {
      EXPECT_TRUE(o[4].empty()) << key;
      continue;
    }
    EXPECT_NEAR(std::stod(o[4]), std::stod(c[4]), kLocalTolerance) << key;
  }
  // C_d and A_v enter only as their product: equal sensitivities of every impact figure.
  for (size_t f = 0; f < std::size(kSensitivityFigures); ++f) {
    const LocalEntry& area = result.impact[3][f];  // kLocalParameters: valve_area
    const LocalEntry& cd = result.impact[4][f];    // discharge_coefficient
    ASSERT_TRUE(area.ok && cd.ok) << kSensitivityFigures[f];
    EXPECT_NEAR(area.value, cd.value, kLocalTolerance) << kSensitivityFigures[f];
  }
}

TEST(Sensitivity, BadStudyFileNamesTheKey) {
  const auto dir = testing::fresh_dir();
  std::string text = read_file(testing::source_path("studies/sensitivity_default.toml").string());
  const size_t at = text.find("frequency = 1.0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 15, "frequency = -1.0");
  const std::string path = (dir / "study.toml").string();
  write_file_atomic(path, text);
  try {
    read_sensitivity(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("frequency"), std::string::npos) << m;
    EXPECT_NE(m.find("must be > 0"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace paa
