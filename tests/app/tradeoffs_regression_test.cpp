// tradeoffs_regression_test.cpp: the committed results of `paa tradeoffs --out results/tradeoffs`
// hold: every feasible design of tradeoffs.json, read from its designs/*.toml and re-evaluated
// on its point's recorded working set (tradeoffs.json "working_set": the impacts, limits,
// tolerances, uncertain parameters and cases the optimiser's last round kept), gives the
// committed objective and margins at every speed; the tighter design each point checked
// ("tighter_design_checked") gives its committed objective on the point's working set too. A
// rerun of the whole study is minutes of CPU; this recomputes its figures from its designs.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/io.h"
#include "app/tradeoffs_report.h"
#include "core/config.h"
#include "core/text.h"
#include "optim/design_problem.h"
#include "studies/tradeoffs.h"
#include "tests/test_support.h"

namespace paa {
namespace {

using nlohmann::json;

// [-] absolute, on figures of order 1 (absorbed fractions, normalised margins): the same binary
// gives the same bits (the fast path is deterministic and the designs are written with the
// shortest round-trip numbers, core/text.h); a different compiler or libm changes the last
// digits of each step, which the adaptive step control and the event location carry to about
// 1e-12 of a figure (the optimize regression test's experience, 1e-9 relative there too). A
// change of the model, the integrator or the evaluation moves these figures by far more.
constexpr double kSameRunTolerance = 1e-9;

DesignProblem working_set_problem(const json& w, const Config& base) {
  DesignProblem p;
  p.base = base;
  p.mass = w.at("mass").get<double>();
  p.speeds = w.at("speeds").get<std::vector<double>>();
  p.stroke_limit = w.at("stroke_limit").get<double>();
  p.deceleration_limit = w.at("deceleration_limit").get<double>();
  p.pressure_limit = w.at("pressure_limit").get<double>();
  p.objective =
      kObjectiveNames.parse(w.at("objective").get<std::string>(), "tradeoffs.json objective");
  p.max_valve_switches = w.at("max_valve_switches").get<long>();
  p.rtol = w.at("rtol").get<double>();
  p.safety_margin = w.at("safety_margin").get<double>();
  for (const json& u : w.at("uncertainty")) {
    UncertainParameter q;
    q.key = u.at("key").get<std::string>();
    q.relative = u.at("relative").get<bool>();
    q.distribution =
        u.at("distribution") == "normal" ? Distribution::kNormal : Distribution::kUniform;
    q.min = u.at("min").get<double>();
    q.max = u.at("max").get<double>();
    q.mean = u.at("mean").get<double>();
    q.sigma = u.at("sigma").get<double>();
    q.truncation = u.at("truncation").get<double>();
    p.uncertainty.push_back(q);
  }
  for (const json& c : w.at("cases")) {
    UncertainCase k;
    for (const UncertainParameter& q : p.uncertainty) k.values.push_back(c.at(q.key).get<double>());
    p.cases.push_back(k);
  }
  return p;
}

DesignPoint design_of(const json& mode) {
  DesignPoint x{};
  for (int i = 0; i < kNumDesignVariables; ++i)
    x[static_cast<size_t>(i)] = mode.at("design").at(design_variable_name(i)).get<double>();
  return x;
}

// The device tables of a committed design file: the adaptive one's schedule is cleared, as the
// optimiser evaluated it ("threshold": "per_speed", each speed's force_ref given to the relay).
Config design_tables(const std::filesystem::path& dir, const std::string& file, const json& mode,
                     const json& working_set) {
  Config c = load_config((dir / file).string());
  EXPECT_EQ(c.controller.sample_period, working_set["controller"]["sample_period"].get<double>());
  EXPECT_EQ(c.controller.delay, working_set["controller"]["delay"].get<double>());
  EXPECT_EQ(c.controller.min_dwell, working_set["controller"]["min_dwell"].get<double>());
  if (mode["threshold"] == "per_speed") {
    EXPECT_EQ(c.controller.schedule_force_ref, mode["force_refs"].get<std::vector<double>>())
        << file << ": the file's schedule is the design's";
    c.controller.schedule_speed.clear();
    c.controller.schedule_force_ref.clear();
  } else {
    EXPECT_EQ(mode["threshold"], "fixed");
    EXPECT_TRUE(c.controller.schedule_speed.empty()) << file;
  }
  return c;
}

DesignEvaluation evaluate(const DesignProblem& p, const json& mode) {
  const DesignEvaluator evaluator(p, 2, IntegratorKind::kFast);
  return mode["threshold"] == "per_speed"
             ? evaluator.evaluate_schedule(design_of(mode),
                                           mode["force_refs"].get<std::vector<double>>())
             : evaluator.evaluate_fixed(design_of(mode));
}

void expect_committed(const DesignEvaluation& e, const json& mode, const std::string& what) {
  EXPECT_EQ(e.feasible, mode["feasible"].get<bool>()) << what;
  EXPECT_NEAR(e.objective, mode["objective"].get<double>(), kSameRunTolerance) << what;
  EXPECT_NEAR(e.violation, mode["violation"].get<double>(), kSameRunTolerance) << what;
  EXPECT_NEAR(e.mean_absorbed, mode["mean_absorbed"].get<double>(), kSameRunTolerance) << what;
  const json& speeds = mode["speeds"];
  ASSERT_EQ(e.speeds.size(), speeds.size()) << what;
  for (size_t i = 0; i < e.speeds.size(); ++i) {
    const SpeedEvaluation& s = e.speeds[i];
    const json& c = speeds[i];
    const std::string at = what + " at " + format_number(s.speed) + " m/s";
    EXPECT_EQ(s.speed, c["speed"].get<double>()) << at;
    EXPECT_EQ(s.force_ref, c["force_ref"].get<double>()) << at;
    EXPECT_EQ(s.feasible, c["feasible"].get<bool>()) << at;
    ASSERT_TRUE(s.figures.absorbed_fraction.has_value() == !c["absorbed_fraction"].is_null()) << at;
    if (s.figures.absorbed_fraction) {
      EXPECT_NEAR(*s.figures.absorbed_fraction, c["absorbed_fraction"].get<double>(),
                  kSameRunTolerance)
          << at;
    }
    EXPECT_NEAR(s.margin_stroke, c["margin_stroke"].get<double>(), kSameRunTolerance) << at;
    EXPECT_NEAR(s.margin_deceleration, c["margin_deceleration"].get<double>(), kSameRunTolerance)
        << at;
    EXPECT_NEAR(s.margin_pressure, c["margin_pressure"].get<double>(), kSameRunTolerance) << at;
    EXPECT_NEAR(s.margin_switches, c["margin_switches"].get<double>(), kSameRunTolerance) << at;
  }
}

// Every feasible design of the report in `dir` (tradeoffs.json, tradeoffs.csv, designs/)
// re-evaluated on its point's working set gives the report's figures; returns the designs and
// the tighter designs checked (counted in `designs`, `checked`).
void expect_reported_figures(const std::filesystem::path& dir, int* designs, int* checked) {
  const json report = json::parse(read_file((dir / "tradeoffs.json").string()));
  // tradeoffs.csv: two rows per point (fixed, adaptive), in the points' order, each naming its
  // design file.
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : text_lines(read_file((dir / "tradeoffs.csv").string()))) {
    rows.emplace_back();
    ASSERT_TRUE(split_csv_line(line, &rows.back())) << line;
  }
  const json& points = report.at("points");
  ASSERT_EQ(rows.size(), 1 + 2 * points.size());
  const size_t file_column = rows[0].size() - 2;
  ASSERT_EQ(rows[0][file_column], "design_file");
  for (size_t i = 0; i < points.size(); ++i) {
    const json& pt = points[i];
    const std::string label =
        pt["axis"].get<std::string>() + " " + format_number(pt["limit"].get<double>());
    for (const char* name : {"fixed", "adaptive"}) {
      const json& mode = pt[name];
      if (!mode["feasible"].get<bool>()) continue;
      const std::vector<std::string>& row = rows[1 + 2 * i + (name[0] == 'a' ? 1 : 0)];
      ASSERT_EQ(row[3], name);
      const json& w = pt.at("working_set");
      const DesignProblem p = working_set_problem(w, design_tables(dir, row[file_column], mode, w));
      expect_committed(evaluate(p, mode), mode, label + " " + name);
      ++*designs;
      if (!mode.contains("tighter_design_checked")) continue;
      // The tighter limit's design on this point's working set (the same device tables: the
      // points differ in a limit only).
      const json& check = mode["tighter_design_checked"];
      for (size_t j = 0; j < points.size(); ++j) {
        if (points[j]["axis"] != pt["axis"] || points[j]["limit"] != check["limit"]) continue;
        const json& from = points[j][name];
        const std::string file = rows[1 + 2 * j + (name[0] == 'a' ? 1 : 0)][file_column];
        const DesignProblem q =
            working_set_problem(w, design_tables(dir, file, from, points[j]["working_set"]));
        const DesignEvaluation e = evaluate(q, from);
        EXPECT_EQ(e.feasible, check["feasible"].get<bool>()) << label << " " << name;
        EXPECT_NEAR(e.objective, check["objective"].get<double>(), kSameRunTolerance)
            << label << " " << name << ": the tighter design checked";
        ++*checked;
      }
    }
  }
}

TEST(TradeoffsRegression, CommittedDesignsGiveTheCommittedFiguresOnTheirWorkingSets) {
  int designs = 0, checked = 0;
  expect_reported_figures(testing::source_path("results/tradeoffs"), &designs, &checked);
  // The committed study has feasible designs and a tighter design checked (tradeoffs.md).
  EXPECT_GT(designs, 0);
  EXPECT_GT(checked, 0);
}

// The report records all that re-evaluation needs: a fresh robust run (the built-in problem
// with its uncertainty, two speeds, small budgets), written and re-read, gives its figures (the
// same binary: the same bits, well inside kSameRunTolerance).
TEST(TradeoffsRegression, AFreshRobustReportGivesItsFiguresOnItsWorkingSets) {
  TradeoffSpec spec;
  spec.problem = default_design_problem();
  spec.problem.speeds = {1.5, 2.5};
  spec.fixed.seed = 5;
  spec.fixed.global_evaluations = 40;
  spec.fixed.local_evaluations = 10;
  spec.adaptive = spec.fixed;
  spec.adaptive.global_evaluations = 4;
  spec.adaptive.local_evaluations = 2;
  spec.robust_rounds = 1;
  spec.deceleration_limits = {15.0 * kStandardGravity, 20.0 * kStandardGravity};
  JobContext context;
  context.threads = 2;
  const TradeoffResult r = run_tradeoffs(spec, context);
  ASSERT_FALSE(r.points.at(0).problem.cases.empty());  // robust: a working set to record
  const std::filesystem::path dir = testing::fresh_dir();
  write_tradeoffs(r, dir.string(), /*plots=*/false, "paa tradeoffs (test)");
  int designs = 0, checked = 0;  // whether a tighter design is checked depends on the small run
  expect_reported_figures(dir, &designs, &checked);
  EXPECT_GT(designs, 0);
}

}  // namespace
}  // namespace paa
