// optimize_command_test.cpp: `paa optimize` (app/optimize_command.h) run in-process: an
// infeasible problem ends with exit code 3 and writes nothing; a small problem end to end
// writes a design that `paa simulate` can load and that keeps every limit on CVODE.
#include "app/optimize_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/io.h"
#include "app/simulate_command.h"
#include "core/config.h"
#include "core/text.h"
#include "optim/design_problem.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

TEST(OptimizeCommand, InfeasibleDecelerationLimitExitsWithThreeAndWritesNothing) {
  const fs::path dir = testing::fresh_dir("infeasible");
  DesignProblem p = default_design_problem();
  p.speeds = {1.0, 5.0};
  p.deceleration_limit = 10 * kStandardGravity;  // below v^2/(2 s) = 14.16 g at 5 m/s
  const fs::path file = dir / "problem.toml";
  write_file_atomic(file.string(), design_problem_toml(p));
  OptimizeArgs a;
  a.problem_path = file.string();
  a.out_dir = (dir / "out").string();
  ::testing::internal::CaptureStderr();
  const int code = optimize_command(a);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 3);
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_NE(err.find("deceleration_limit"), std::string::npos) << err;
  EXPECT_NE(err.find("cannot be met"), std::string::npos) << err;
  EXPECT_NE(err.find("41.6"), std::string::npos) << err;  // 14.16 g / 10 g - 1 = 41.6 %
}

TEST(OptimizeCommand, BadProblemFileThrowsNamingFileAndKey) {
  const fs::path dir = testing::fresh_dir("bad");
  const fs::path file = dir / "problem.toml";
  write_file_atomic(file.string(),
                    "[problem]\nmass = 3\nspeeds = [5.0]\nstroke_limit = 0.09\n"
                    "deceleration_limit = 150\npressure_limit = 3e6\n"
                    "[design]\nvalve_area = [4e-5, 1e-6]\n");
  OptimizeArgs a;
  a.problem_path = file.string();
  a.out_dir = (dir / "out").string();
  try {
    optimize_command(a);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file.string()), std::string::npos) << m;
    EXPECT_NE(m.find("[design] valve_area"), std::string::npos) << m;
    EXPECT_NE(m.find("min must be <= max"), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// Issue 12 item 5: a calibrated model (the device plus named effects, as paa diagnose writes
// calibrated.toml) as the problem's device tables: the design is made on it, the report says
// so, and the written design carries the effects to paa simulate.
TEST(OptimizeCommand, DesignsOnACalibratedModelAndSaysSo) {
  const fs::path dir = testing::fresh_dir("calibrated");
  DesignProblem p = ideal_relay_design_problem();
  p.speeds = {2.0, 3.0};
  p.base.effects.set(effect_parameter("viscous_friction.damping"), 50.0);
  const fs::path file = dir / "problem.toml";
  write_file_atomic(file.string(), design_problem_toml(p));
  EXPECT_NE(read_file(file.string()).find("[effects.viscous_friction]"), std::string::npos);
  OptimizeArgs a;
  a.problem_path = file.string();
  a.out_dir = (dir / "out").string();
  a.evaluations = 60;
  a.adaptive_evaluations = 4;
  a.compare_global = false;
  a.bound = false;
  a.ideal = false;
  a.plots = false;
  a.samples = 0;
  ASSERT_EQ(optimize_command(a), 0);
  const nlohmann::json r = nlohmann::json::parse(read_file((dir / "out" / "report.json").string()));
  EXPECT_EQ(r["problem"]["effects"]["viscous_friction"]["damping"], 50.0);
  EXPECT_EQ(r["format"], "paa-optimize/1");
  EXPECT_EQ(r["provenance"]["input"], file.string());
  const std::string md = read_file((dir / "out" / "report.md").string());
  EXPECT_NE(md.find("effects: viscous_friction (damping = 50 N s/m)"), std::string::npos) << md;
  const Config c = load_config((dir / "out" / "design.toml").string());
  EXPECT_EQ(c.effects[effect_parameter("viscous_friction.damping")], 50.0);
}

TEST(OptimizeCommand, SmallProblemEndToEnd) {
  const fs::path dir = testing::fresh_dir("small");
  DesignProblem p = default_design_problem();  // robust: 2 to 4 kg, the device's tolerances
  p.speeds = {1.5, 3.0};
  const fs::path file = dir / "problem.toml";
  write_file_atomic(file.string(), design_problem_toml(p));
  OptimizeArgs a;
  a.problem_path = file.string();
  a.out_dir = (dir / "out").string();
  a.evaluations = 400;
  a.adaptive_evaluations = 20;
  a.compare_global = false;
  a.plots = true;  // the gnuplot scripts are checked below (issue 13 section 2)
  a.bound_intervals = 20;
  a.samples = 20;
  ASSERT_EQ(optimize_command(a), 0);
  const nlohmann::json r = nlohmann::json::parse(read_file((dir / "out" / "report.json").string()));
  EXPECT_EQ(r["seed"], 1);
  ASSERT_TRUE(r["fixed"]["evaluation"]["feasible"].get<bool>());
  EXPECT_TRUE(r["fixed"]["cvode_all_limits_kept"].get<bool>());
  EXPECT_GT(r["simulations"].get<long>(), 0);
  EXPECT_GT(r["wall_time"].get<double>(), 0.0);
  // design.toml loads with the device config reader and is the fixed design at 5 m/s.
  const Config c = load_config((dir / "out" / "design.toml").string());
  EXPECT_EQ(c.drive.kind, DriveKind::kImpact);
  EXPECT_EQ(c.drive.impact.speed, 3.0);
  EXPECT_EQ(c.drive.impact.mass, 3.0);  // the centre of the mass range
  // Robust design (issue 12): the worst cases re-run on CVODE, the samples counted with their
  // bound, the ideal relay's promise beside the controller as built.
  const nlohmann::json& robust = r["robust"];
  ASSERT_TRUE(robust.is_object());
  EXPECT_GE(robust["working_set"].size(), 2u);
  EXPECT_EQ(robust["fixed"]["samples_cvode"]["samples"], 20);
  EXPECT_EQ(robust["fixed"]["samples_cvode"]["seed"], 1);
  EXPECT_EQ(robust["fixed"]["worst_cases_cvode"]["speeds"].size(), 2u);
  EXPECT_LE(robust["fixed"]["samples_cvode"]["breaks_any"].get<long>(), 20);
  EXPECT_TRUE(r["ideal_relay"].is_object());
  const std::string md = read_file((dir / "out" / "report.md").string());
  EXPECT_NE(md.find("## Robust design"), std::string::npos);
  EXPECT_NE(md.find("## The ideal relay against the controller as built"), std::string::npos);
  // Multistart in both modes (issue 12 item 6): each start's best in the JSON and the table, no
  // start better than the design.
  EXPECT_NE(md.find("### Multistart: the spread of optima"), std::string::npos);
  for (const char* mode : {"fixed", "adaptive"}) {
    const nlohmann::json& starts = r[mode]["starts"];
    ASSERT_GE(starts.size(), 1u) << mode;
    for (const nlohmann::json& s : starts) {
      EXPECT_GT(s["evaluations"].get<long>(), 0) << mode;
      if (s["feasible"].get<bool>() && r[mode]["evaluation"]["feasible"].get<bool>())
        EXPECT_LE(s["objective"].get<double>(), r[mode]["evaluation"]["objective"].get<double>());
    }
  }
  EXPECT_EQ(c.controller.force_ref, r["fixed"]["design"]["force_ref"].get<double>());
  EXPECT_EQ(c.device.valve_area, r["fixed"]["design"]["valve_area"].get<double>());
  // The adaptive design's schedule run by `paa simulate --speeds` reproduces the report's rows
  // of the schedule at the centre case (the same runs: equal figures).
  SimulateArgs sa;
  sa.config_path = (dir / "out" / "design_adaptive.toml").string();
  sa.out_dir = (dir / "sim").string();
  sa.rtol = r["problem"]["rtol"].get<double>();
  sa.speeds = "1.5:3:2";
  std::ostringstream table;
  ASSERT_EQ(run_simulate(sa, table), 0) << table.str();
  const std::string csv = read_file((dir / "sim" / "speeds.csv").string());
  const nlohmann::json& rows = r["adaptive_schedule_nominal"]["speeds"];
  ASSERT_EQ(rows.size(), 2u);
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  for (const nlohmann::json& row : rows) {
    ASSERT_TRUE(std::getline(lines, line));
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string cell; std::getline(cs, cell, ',');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 9u) << line;
    EXPECT_EQ(std::stod(cells[0]), row["speed"].get<double>());
    EXPECT_EQ(std::stod(cells[1]), row["force_ref"].get<double>());
    EXPECT_EQ(std::stod(cells[3]), row["stroke_used"].get<double>());
    EXPECT_EQ(std::stod(cells[4]), row["peak_deceleration"].get<double>());
    EXPECT_EQ(std::stod(cells[5]), row["absorbed_fraction"].get<double>());
    EXPECT_EQ(std::stol(cells[8]), row["valve_switches"].get<long>());
  }
  // The evaluation log: one line per evaluation of every optimisation run, with the design.
  {
    std::istringstream log(read_file((dir / "out" / "evaluations.csv").string()));
    std::string header, line;
    std::getline(log, header);
    EXPECT_NE(header.find("min_margin_switches"), std::string::npos) << header;
    EXPECT_NE(header.find("hysteresis"), std::string::npos) << header;
    long lines = 0;
    while (std::getline(log, line)) ++lines;
    long expected =
        r["fixed"]["evaluations"].get<long>() + r["adaptive"]["evaluations"].get<long>();
    EXPECT_GT(lines, expected);  // plus the nominal round and the ideal relay's runs
  }
  for (const char* f : {"report.md", "speeds.csv", "history_fixed.csv", "history_adaptive.csv"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  }
  // Issue 13 section 2: the report's tables for people hold 4 significant figures.
  // (The checks themselves find what they look for: a float artefact, a column without unit.)
  EXPECT_EQ(testing::long_table_numbers(
                "| V [m^3] | runs |\n|---|---|\n| 8.846200000000001e-05 | 12 |\n"),
            std::vector<std::string>{"V [m^3]: 8.846200000000001e-05"});
  EXPECT_EQ(testing::numeric_columns_without_unit("speed,stage,t [s]\n1,global,2\n"),
            std::vector<std::string>{"speed"});
  EXPECT_EQ(testing::long_table_numbers(md), std::vector<std::string>{});
  EXPECT_NE(md.find("| volume_C0 | cm^3 |"), std::string::npos);  // people's units
  // Issue 13 section 3: every CSV optimize writes names each column's unit, the curves
  // (curves/*.csv: simulate's timeseries.csv, studies/summary.h timeseries_csv) included.
  EXPECT_TRUE(fs::exists(dir / "out" / "curves" / "fixed_0.csv"));
  EXPECT_EQ(testing::csv_columns_without_unit(dir / "out"), std::vector<std::string>{});
  // The JSON report carries its format and provenance.
  EXPECT_EQ(r["format"], "paa-optimize/1");
  EXPECT_TRUE(r["provenance"].contains("commit"));
  // The plots draw the limits: the stroke limit on the stroke and both force-stroke plots, the
  // deceleration limit on its plot (the scripts kept beside the PNGs, app/plots.h).
  const std::string stroke = "stroke limit " + table_number(p.stroke_limit * 1e3) + " mm";
  const std::string decel =
      "deceleration limit " + table_number(p.deceleration_limit / kStandardGravity) + " g";
  for (const auto& [plot, mark] :
       {std::pair<const char*, const std::string*>{"stroke_vs_speed", &stroke},
        {"force_stroke_fixed", &stroke},
        {"force_stroke_adaptive", &stroke},
        {"deceleration_vs_speed", &decel}}) {
    const fs::path gp = dir / "out" / (std::string(plot) + ".gp");
    ASSERT_TRUE(fs::exists(gp)) << gp << " (gnuplot is needed by this test)";
    const std::string text = read_file(gp.string());
    EXPECT_NE(text.find(*mark), std::string::npos) << plot;
    EXPECT_NE(text.find("set key outside"), std::string::npos) << plot;  // key off the data
  }
  // The force-stroke stroke limit is a vertical line at it; the stroke axis has headroom above
  // the limit (the line is not on the border).
  EXPECT_NE(read_file((dir / "out" / "force_stroke_fixed.gp").string())
                .find("set arrow from first " + format_number(p.stroke_limit * 1e3) + ", graph 0"),
            std::string::npos);
  // history.png: feasible objectives and the infeasible violations on their own log axis.
  const std::string history = read_file((dir / "out" / "history.gp").string());
  EXPECT_NE(history.find("set multiplot layout 2,1"), std::string::npos);
  EXPECT_NE(history.find("set logscale y"), std::string::npos);
  EXPECT_EQ(history.find("merit"), std::string::npos);
}

}  // namespace
}  // namespace paa
