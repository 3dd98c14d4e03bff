// sensitivity_report_test.cpp: the sensitivity job (studies/sensitivity.h) and its local.csv
// (app/sensitivity_report.h) against its committed
// results (results/studies/sensitivity/local.csv, `paa sensitivity
// studies/sensitivity_default.toml`): the local tables of the default study, rerun without the
// global part, agree entry by entry; and its physics: valve_area and discharge_coefficient enter
// only as C_d A_v (MODEL.md eq 20), so their rows are equal.
#include "app/sensitivity_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "app/io.h"
#include "app/sensitivity_report.h"
#include "core/parameters.h"
#include "core/text.h"
#include "tests/test_support.h"

namespace paa {
namespace {

// local.csv as (test, figure, parameter, method) -> the cells test, figure, parameter, value,
// d_ln_y_d_ln_p, method, smooth, found by their header names without the unit ("value
// [parameter_unit]" is "value"), so that a table written before the units were added to the
// header reads the same.
std::map<std::string, std::vector<std::string>> read_local(const std::string& text) {
  std::map<std::string, std::vector<std::string>> rows;
  const std::vector<std::string> lines = text_lines(text);
  std::vector<std::string> header;
  EXPECT_TRUE(!lines.empty() && split_csv_line(lines[0], &header));
  std::vector<size_t> col;
  for (const char* name :
       {"test", "figure", "parameter", "value", "d_ln_y_d_ln_p", "method", "smooth"}) {
    size_t k = 0;
    while (k < header.size() && header[k].substr(0, header[k].find(" [")) != name) ++k;
    EXPECT_LT(k, header.size()) << name;
    col.push_back(k);
  }
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> c;
    EXPECT_TRUE(split_csv_line(lines[i], &c)) << lines[i];
    if (c.size() != header.size()) continue;
    std::vector<std::string> picked;
    for (size_t k : col) picked.push_back(k < c.size() ? c[k] : "");
    rows[picked[0] + "/" + picked[1] + "/" + picked[2] + "/" + picked[5]] = picked;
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

// The default global study varies volume_C0, the largest local sensitivity of the impact
// figures (issue 13), and bootstraps Morris mu* with a seed of its own.
TEST(Sensitivity, DefaultGlobalStudyHoldsVolumeC0) {
  const SensitivitySpec spec =
      read_sensitivity(testing::source_path("studies/sensitivity_default.toml").string());
  ASSERT_TRUE(spec.global);
  bool found = false;
  for (const SensitivityRange& r : spec.ranges) {
    if (r.name != "device.volume_C0") continue;
    found = true;
    const double design = get_parameter(spec.config, "device.volume_C0");  // [m^3]
    EXPECT_LT(r.min, design);  // the range holds the design point
    EXPECT_GT(r.max, design);
  }
  EXPECT_TRUE(found);
  EXPECT_GT(spec.morris_bootstrap.resamples, 0);
  EXPECT_NE(spec.morris_bootstrap.seed, spec.saltelli.seed);
  EXPECT_NE(spec.morris_bootstrap.seed, spec.morris.seed);
}

// Every CSV header cell with a number below it carries a unit, "name [unit]" (the text columns:
// test, figure, parameter, method, smooth, note, and the unit columns themselves, do not).
TEST(Sensitivity, EveryNumericCsvColumnCarriesItsUnit) {
  SensitivitySpec spec =
      read_sensitivity(testing::source_path("studies/sensitivity_default.toml").string());
  spec.global = false;
  spec.rtol = 1e-8;  // the headers only: a looser tolerance is enough
  const SensitivityResult result = run_sensitivity(spec, JobContext{});
  const auto dir = testing::fresh_dir();
  write_sensitivity(result, dir.string());
  std::vector<std::string> header;
  ASSERT_TRUE(split_csv_line(text_lines(read_file((dir / "local.csv").string())).at(0), &header));
  const std::set<std::string> text = {"test",   "figure", "parameter", "parameter_unit",
                                      "method", "smooth", "note"};
  for (const std::string& h : header) {
    if (text.count(h)) continue;
    EXPECT_NE(h.find(" ["), std::string::npos) << h;
    EXPECT_EQ(h.back(), ']') << h;
  }
  // The tornado charts of the local entries were drawn (gnuplot ran the scripts).
  for (const char* f : kSensitivityFigures) {
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("tornado_local_") + f + ".png"))) << f;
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
