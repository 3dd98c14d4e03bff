// sweep_report_test.cpp: the reports of a sweep (app/sweep_report.h) from a sweep.csv made by
// hand (no simulation): the heat maps' gnuplot scripts use display units and one colour scale
// for every speed, a Latin hypercube gets scatter plots, summary.md names the best feasible
// point (or says that none is feasible) with 4 significant figures, and every numeric column
// of sweep.csv carries its unit.
#include "app/sweep_report.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "core/tables.h"
#include "core/text.h"
#include "optim/design_problem.h"
#include "studies/display_units.h"
#include "studies/summary.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

const char* kGrid = R"(
[test]
drive = "impact"
mass = 3.0
speed = 5.0

[sweep]
heatmap = { figure = "peak_deceleration", x = "initial.pressure", y = "device.valve_area" }

[[sweep.parameter]]
name = "test.speed"
values = [3.0, 5.0]

[[sweep.parameter]]
name = "initial.pressure"
min = 2e5
max = 6e5
points = 3

[[sweep.parameter]]
name = "device.valve_area"
min = 1e-6
max = 5e-6
points = 3
)";

// A made-up but well-formed sweep.csv: every figure cell `base + point` (SI), the peak
// deceleration `decel(point)`, the status `status(point)`.
template <class Decel, class Status>
std::string made_csv(const SweepStudy& s, Decel decel, Status status) {
  CsvTable t(sweep_header(s));
  const auto points = sweep_points(s);
  const std::vector<std::string> figures = sweep_figure_names(s);
  for (size_t i = 0; i < points.size(); ++i) {
    std::vector<std::string> row = {std::to_string(i)};
    for (double v : points[i]) row.push_back(format_number(v));
    row.push_back(status(i));
    for (const std::string& f : figures) {
      row.push_back(format_number(f == "peak_deceleration" ? decel(i) : 0.01 * (1.0 + i)));
    }
    t.add_row(row);
  }
  return t.str();
}

std::string line_starting(const std::string& text, const std::string& start) {
  for (const std::string& l : text_lines(text)) {
    if (l.rfind(start, 0) == 0) return l;
  }
  return "";
}

SweepStudy study(const std::string& text) {
  return read_sweep_study(parse_study(text, "made.toml", {"sweep"}));
}

TEST(SweepReport, HeatMapsUseDisplayUnitsAndOneColourScaleForTheSpeeds) {
  const SweepStudy s = study(kGrid);
  const fs::path dir = testing::fresh_dir();
  // Speed 3 (points 0-8): 100..180 m/s^2, speed 5 (points 9-17): 300..380; the point of the
  // highest deceleration (17) infeasible.
  const std::string csv = made_csv(
      s, [](size_t i) { return (i < 9 ? 100.0 : 210.0) + 10.0 * i; },
      [](size_t i) { return i == 17 ? std::string("limit_broken: x") : std::string("ok"); });
  write_sweep_reports(s, dir.string(), csv, SweepRunReport{}, 1);
  const std::string gp1 = testing::read_text(dir / "heatmap_1.gp");
  const std::string gp2 = testing::read_text(dir / "heatmap_2.gp");
  ASSERT_FALSE(gp1.empty()) << "gnuplot did not draw heatmap_1";
  ASSERT_FALSE(gp2.empty()) << "gnuplot did not draw heatmap_2";
  for (const std::string& gp : {gp1, gp2}) {
    EXPECT_NE(gp.find("set xlabel 'initial.pressure [kPa]'"), std::string::npos) << gp;
    EXPECT_NE(gp.find("set ylabel 'device.valve_area [mm^2]'"), std::string::npos) << gp;
    EXPECT_NE(gp.find("set cblabel 'peak_deceleration [g]'"), std::string::npos) << gp;
    EXPECT_EQ(gp.find("[SI]"), std::string::npos) << gp;
    EXPECT_EQ(gp.find("feasible points"), std::string::npos) << "a dot on every point";
    EXPECT_NE(gp.find("feasible boundary"), std::string::npos);
  }
  // One colour scale: the range over both speeds (100 .. 380 m/s^2), in g.
  const std::string cb = line_starting(gp1, "set cbrange");
  EXPECT_EQ(cb, line_starting(gp2, "set cbrange"));
  EXPECT_EQ(cb, "set cbrange [" + format_number(100.0 / kStandardGravity) + ":" +
                    format_number(380.0 / kStandardGravity) + "]");
  // The plotted data are in the displayed units (Pa -> kPa, m^2 -> mm^2, m/s^2 -> g): the first
  // point of speed 3 is 2e5 Pa, 1e-6 m^2, 100 m/s^2.
  const std::vector<std::string> dat = text_lines(testing::read_text(dir / "heatmap_1.dat"));
  ASSERT_GE(dat.size(), 2u);
  EXPECT_EQ(dat[0],
            "# initial.pressure [kPa] device.valve_area [mm^2] peak_deceleration [g] "
            "feasible (display units; sweep.csv: SI)");
  EXPECT_EQ(dat[1], "200 1 " + fmt::format("{:.12g}", 100.0 / kStandardGravity) + " 1");
  // The titles name the speed in its unit.
  EXPECT_NE(gp1.find("peak_deceleration at test.speed = 3 m/s"), std::string::npos);
  EXPECT_NE(gp2.find("peak_deceleration at test.speed = 5 m/s"), std::string::npos);
}

TEST(SweepReport, SummaryNamesTheBestFeasiblePointWithFourSignificantFigures) {
  const SweepStudy s = study(kGrid);
  const fs::path dir = testing::fresh_dir();
  // The lowest deceleration is point 0 (100 m/s^2) but infeasible: the best feasible is point
  // 1 (101.234567 m/s^2 = 10.32 g), at speed 3, 2e5 Pa, 3e-6 m^2.
  const std::string csv = made_csv(
      s, [](size_t i) { return i == 0   ? 100.0
                               : i == 1 ? 101.234567
                                        : 150.0 + i; },
      [](size_t i) { return i == 0 ? std::string("bottomed_out") : std::string("ok"); });
  write_sweep_reports(s, dir.string(), csv, SweepRunReport{}, 1);
  const std::string md = testing::read_text(dir / "summary.md");
  const std::string best = line_starting(md, "Best feasible point");
  EXPECT_EQ(best,
            "Best feasible point (lowest peak_deceleration: the heat map's figure): point 1, "
            "test.speed = 3 m/s, initial.pressure = 200 kPa, device.valve_area = 3 mm^2: "
            "peak_deceleration = 10.32 g (stroke_used 20 mm, absorbed_fraction 0.02, "
            "peak_pressure 2e-05 kPa).")
      << md;
  // No number with more than 4 significant figures in the tables (17-digit artefacts).
  const std::regex long_number("[0-9]\\.[0-9]{5,}|[0-9]{5,}\\.[0-9]");
  for (const std::string& l : text_lines(md)) {
    if (l.rfind("|", 0) == 0) EXPECT_FALSE(std::regex_search(l, long_number)) << l;
  }
  EXPECT_NE(md.find("| stroke_used | mm | 20 | 180 |"), std::string::npos) << md;
}

TEST(SweepReport, SummarySaysWhenNoPointIsFeasible) {
  const SweepStudy s = study(kGrid);
  const fs::path dir = testing::fresh_dir();
  const std::string csv = made_csv(
      s, [](size_t i) { return 100.0 + i; },
      [](size_t) { return std::string("limit_broken: stroke_used > 0.001"); });
  write_sweep_reports(s, dir.string(), csv, SweepRunReport{}, 1);
  const std::string md = testing::read_text(dir / "summary.md");
  EXPECT_EQ(line_starting(md, "Best feasible point"),
            "Best feasible point (lowest peak_deceleration: the heat map's figure): none; no "
            "point of the 18 is feasible (status ok).");
  EXPECT_NE(md.find("0 of 9 points feasible (no boundary: none feasible)"), std::string::npos);
}

// The sweep's JSON (to_json, what paa.sweep returns as "study" and "run"): the design, the
// swept parameters (a ranged one with its interval), a limit's open side null, the run's counts
// and the provenance with the seed of a Latin hypercube.
TEST(SweepReport, ToJsonHoldsTheStudyTheRunAndTheProvenance) {
  std::string text = kGrid;
  text.replace(text.find("[sweep]\n"), 8, "[sweep]\ndesign = \"lhs\"\nsamples = 6\nseed = 3\n");
  text.replace(text.find("points = 3\n"), 11, "");
  text.replace(text.find("points = 3\n"), 11, "");
  text += "\n[sweep.limits]\nstroke_used = { max = 0.06 }\n";
  const SweepStudy s = study(text);
  SweepRunReport report;
  report.points = 12;
  report.computed = 7;
  report.chunks = 1;
  const nlohmann::json j = to_json(s, report, 3);
  EXPECT_EQ(j["study"]["design"], "lhs");
  EXPECT_EQ(j["study"]["samples"], 6);
  EXPECT_EQ(j["study"]["seed"], 3);
  EXPECT_EQ(j["study"]["source"], "made.toml");
  ASSERT_EQ(j["study"]["parameters"].size(), 3u);
  EXPECT_EQ(j["study"]["parameters"][0]["name"], "test.speed");
  EXPECT_EQ(j["study"]["parameters"][0]["values"], nlohmann::json::array({3.0, 5.0}));
  EXPECT_FALSE(j["study"]["parameters"][0].contains("min"));
  EXPECT_EQ(j["study"]["parameters"][1]["ranged"], true);
  EXPECT_EQ(j["study"]["parameters"][1]["min"], 2e5);
  EXPECT_EQ(j["study"]["parameters"][1]["max"], 6e5);
  EXPECT_TRUE(j["study"]["limits"]["stroke_used"]["min"].is_null());
  EXPECT_EQ(j["study"]["limits"]["stroke_used"]["max"], 0.06);
  EXPECT_EQ(j["run"]["points"], 12);
  EXPECT_EQ(j["run"]["computed"], 7);
  EXPECT_EQ(j["run"]["threads"], 3);
  EXPECT_EQ(j["provenance"]["seed"], 3);
  EXPECT_EQ(j["provenance"], sweep_provenance_json(s));
}

TEST(SweepReport, LatinHypercubeGetsScatterPlots) {
  std::string text = kGrid;
  text.replace(text.find("[sweep]\n"), 8, "[sweep]\ndesign = \"lhs\"\nsamples = 6\nseed = 3\n");
  text.replace(text.find("points = 3\n"), 11, "");
  text.replace(text.find("points = 3\n"), 11, "");
  const SweepStudy s = study(text);
  ASSERT_TRUE(s.lhs);
  const fs::path dir = testing::fresh_dir();
  const std::string csv = made_csv(
      s, [](size_t i) { return 100.0 + i; },
      [](size_t i) { return i % 2 ? std::string("ok") : std::string("bottomed_out"); });
  write_sweep_reports(s, dir.string(), csv, SweepRunReport{}, 1);
  // One scatter plot per speed (the ranged parameters are not sliced), no heat map.
  EXPECT_TRUE(fs::exists(dir / "scatter_1.png"));
  EXPECT_TRUE(fs::exists(dir / "scatter_2.png"));
  EXPECT_FALSE(fs::exists(dir / "scatter_3.png"));
  EXPECT_FALSE(fs::exists(dir / "heatmap_1.png"));
  const std::string gp = testing::read_text(dir / "scatter_1.gp");
  EXPECT_NE(gp.find("lc palette notitle"), std::string::npos) << gp;  // coloured by the figure
  EXPECT_NE(gp.find("title 'feasible'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set xlabel 'initial.pressure [kPa]'"), std::string::npos);
  EXPECT_EQ(line_starting(gp, "set cbrange"),
            line_starting(testing::read_text(dir / "scatter_2.gp"), "set cbrange"));
  EXPECT_NE(testing::read_text(dir / "summary.md").find("![test.speed = 5 m/s](scatter_2.png)"),
            std::string::npos);
}

// Every column of sweep.csv but the point number and the status carries its unit, "name
// [unit]" (the suite's convention), for an impact and a kinematic drive.
TEST(SweepReport, EveryNumericCsvColumnCarriesItsUnit) {
  const std::string sine = R"(
[test]
drive = "sine"
amplitude = 0.02
frequency = 1.0
cycles = 2

[sweep]

[[sweep.parameter]]
name = "test.frequency"
values = [1.0, 2.0]

[[sweep.parameter]]
name = "initial.pressure"
values = [2e5, 4e5]

[[sweep.parameter]]
name = "device.valve_area"
values = [1e-6, 2e-6]
)";
  const std::regex with_unit_re("[A-Za-z0-9_.]+ \\[[^\\]]+\\]");
  for (const std::string& text : {std::string(kGrid), sine}) {
    const std::vector<std::string> header = sweep_header(study(text));
    ASSERT_GT(header.size(), 5u);
    EXPECT_EQ(header[0], "point");
    EXPECT_EQ(header[4], "status");
    for (size_t i = 1; i < header.size(); ++i) {
      if (i == 4) continue;
      EXPECT_TRUE(std::regex_match(header[i], with_unit_re)) << header[i];
    }
  }
  EXPECT_EQ(sweep_header(study(kGrid))[2], "initial.pressure [Pa]");
}

}  // namespace
}  // namespace paa
