// paa tradeoffs (studies/tradeoffs.h, its report app/tradeoffs_report.h): a point is the
// problem with one limit replaced and optimised as paa optimize optimises it; a limit no
// design can meet is named, not optimised; every feasible design is a file paa simulate loads.
#include "studies/tradeoffs.h"

#include <gtest/gtest.h>

#include "app/io.h"
#include "app/tradeoffs_report.h"
#include "core/input_error.h"
#include "optim/robust_design.h"
#include "tests/test_support.h"

namespace paa {
namespace {

// A small nominal problem (the ideal relay, no uncertainty, two speeds) and small budgets:
// the test checks the plumbing, not the optimiser's reach.
TradeoffSpec small_spec() {
  TradeoffSpec s;
  s.problem = ideal_relay_design_problem();
  s.problem.speeds = {2.0, 3.0};
  s.fixed.seed = 3;
  s.fixed.global_evaluations = 60;
  s.fixed.local_evaluations = 12;
  s.adaptive = s.fixed;
  s.adaptive.global_evaluations = 6;
  s.adaptive.local_evaluations = 2;
  return s;
}

TEST(Tradeoffs, EachPointIsTheProblemWithItsLimitOptimisedAsOptimizeDoes) {
  TradeoffSpec spec = small_spec();
  // 2 g: stopping 3 m/s within 90 mm needs v^2/(2 s) = 50 m/s^2 = 5.1 g at least.
  spec.deceleration_limits = {2.0 * kStandardGravity, 15.0 * kStandardGravity};
  spec.stroke_limits = {0.08};
  std::vector<std::string> lines;
  JobContext context;
  context.threads = 2;
  context.log = [&](const std::string& l) { lines.push_back(l); };
  const TradeoffResult r = run_tradeoffs(spec, context);
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(lines.size(), 3u);
  EXPECT_EQ(r.seed, 3u);

  const TradeoffPoint& infeasible = r.points[0];
  ASSERT_FALSE(infeasible.infeasible.empty());
  EXPECT_NE(infeasible.infeasible.front().find("deceleration_limit"), std::string::npos);
  EXPECT_FALSE(infeasible.fixed.optimised);
  EXPECT_FALSE(infeasible.adaptive.feasible);
  EXPECT_NE(lines[0].find("infeasible before optimising"), std::string::npos);

  // The 15 g point equals optimize_robust on the problem with that limit, value for value.
  DesignProblem p = spec.problem;
  p.deceleration_limit = 15.0 * kStandardGravity;
  const ModeOptimizer plain = [](const std::string&, const DesignEvaluator& e, ThresholdMode m,
                                 const OptimizerSettings& s) { return optimize_design(e, m, s); };
  const RobustOptimization direct =
      optimize_robust(p, spec.fixed, spec.adaptive, 2, plain, spec.robust_rounds);
  const TradeoffPoint& at15 = r.points[1];
  EXPECT_TRUE(at15.infeasible.empty());
  EXPECT_EQ(at15.problem.deceleration_limit, p.deceleration_limit);
  EXPECT_EQ(at15.fixed.feasible, direct.fixed.evaluation.feasible);
  EXPECT_EQ(at15.fixed.objective, direct.fixed.evaluation.objective);
  EXPECT_EQ(at15.fixed.point, direct.fixed.point);
  EXPECT_EQ(at15.adaptive.objective, direct.adaptive.evaluation.objective);
  EXPECT_EQ(at15.adaptive.force_refs, direct.adaptive.force_refs);
  // The stroke point replaced the stroke limit, not the deceleration limit.
  EXPECT_EQ(r.points[2].problem.stroke_limit, 0.08);
  EXPECT_EQ(r.points[2].problem.deceleration_limit, spec.problem.deceleration_limit);

  // The report: every feasible design is a config paa simulate loads, with the point's limit.
  const std::filesystem::path dir = testing::fresh_dir();
  write_tradeoffs(r, dir.string(), /*plots=*/false, "paa tradeoffs (test)");
  for (const char* f : {"tradeoffs.csv", "tradeoffs.json", "tradeoffs.md"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  ASSERT_TRUE(at15.fixed.feasible && at15.adaptive.feasible);  // 15 g at 2-3 m/s: easy
  const Config fixed = load_config((dir / "designs/deceleration_15g_fixed.toml").string());
  EXPECT_EQ(fixed.controller.force_ref, at15.fixed.point[kVarForceRef]);
  EXPECT_EQ(fixed.device.valve_area, at15.fixed.point[kVarValveArea]);
  const Config adaptive = load_config((dir / "designs/deceleration_15g_adaptive.toml").string());
  EXPECT_EQ(adaptive.controller.schedule_force_ref, at15.adaptive.force_refs);
  EXPECT_FALSE(std::filesystem::exists(dir / "designs/deceleration_2g_fixed.toml"));
  // Issue 13: the tables for people hold 4 significant figures (the objective's fixed 4
  // decimals aside), every numeric CSV column names its unit.
  EXPECT_EQ(testing::long_table_numbers(testing::read_text(dir / "tradeoffs.md")),
            std::vector<std::string>{});
  for (const char* f : {"tradeoffs.csv", "tradeoffs_deceleration.csv", "tradeoffs_stroke.csv"})
    EXPECT_EQ(testing::numeric_columns_without_unit(testing::read_text(dir / f)),
              std::vector<std::string>{})
        << f;

  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j["format"], "paa-tradeoffs/1");
  EXPECT_TRUE(j["provenance"].contains("commit"));
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_TRUE(j["points"][0]["fixed"]["objective"].is_null());
}

// A looser limit's design is at least the tighter limit's design evaluated on its problem (it
// admits it): the tighter design is carried over where it is better, and says so.
TEST(Tradeoffs, ALooserLimitKeepsAtLeastTheTighterLimitsDesign) {
  TradeoffSpec spec = small_spec();
  spec.deceleration_limits = {12.0 * kStandardGravity, 20.0 * kStandardGravity};
  JobContext context;
  context.threads = 2;
  const TradeoffResult r = run_tradeoffs(spec, context);
  ASSERT_EQ(r.points.size(), 2u);
  const TradeoffPoint &tight = r.points[0], &loose = r.points[1];
  ASSERT_TRUE(tight.fixed.holds && loose.fixed.holds);
  const DesignEvaluator evaluator(loose.problem, 2, IntegratorKind::kFast);
  const DesignEvaluation e = evaluator.evaluate_fixed(tight.fixed.point);
  ASSERT_TRUE(e.feasible);
  EXPECT_GE(loose.fixed.objective, e.objective);
  if (loose.fixed.carried_from > 0.0) {
    EXPECT_EQ(loose.fixed.carried_from, tight.limit);
    EXPECT_EQ(loose.fixed.point, tight.fixed.point);
    EXPECT_GT(loose.fixed.objective, loose.fixed.own_objective);
  } else {
    EXPECT_EQ(loose.fixed.objective, loose.fixed.own_objective);
  }
}

// A looser limit admits every design of a tighter one: an optimum below a tighter limit's is
// the optimiser's reach, and the report says so (here made by hand: 20 g worse than 15 g).
TEST(Tradeoffs, ALooserLimitBelowATighterOneIsFlagged) {
  TradeoffResult r;
  for (const auto& [g, objective] : {std::pair{15.0, 0.999}, {20.0, 0.99}, {25.0, 0.9995}}) {
    TradeoffPoint p;
    p.axis = TradeoffAxis::kDeceleration;
    p.limit = g * kStandardGravity;
    p.problem = ideal_relay_design_problem();
    p.problem.deceleration_limit = p.limit;
    for (TradeoffMode* m : {&p.fixed, &p.adaptive}) {
      m->optimised = m->feasible = m->holds = true;
      m->objective = objective;
      m->point = initial_point(p.problem);
      m->force_refs.assign(p.problem.speeds.size(), m->point[kVarForceRef]);
    }
    r.points.push_back(p);
  }
  const std::filesystem::path dir = testing::fresh_dir();
  write_tradeoffs(r, dir.string(), /*plots=*/false, "paa tradeoffs (test)");
  const std::string md = read_file((dir / "tradeoffs.md").string());
  EXPECT_NE(md.find("| 20 g | 0.9900 (below 0.9990 at the tighter 15 g"), std::string::npos) << md;
  EXPECT_EQ(md.find("| 25 g | 0.9995 (below"), std::string::npos) << md;
}

TEST(Tradeoffs, LimitRangesAreStrict) {
  const std::vector<double> g = parse_limit_range("10:25:4", "--deceleration-limits", 9.80665);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_DOUBLE_EQ(g[0], 98.0665);
  EXPECT_DOUBLE_EQ(g[3], 25 * 9.80665);
  auto message = [](const std::string& text) {
    try {
      parse_limit_range(text, "--stroke-limits", 1e-3);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("90:50:3").find("--stroke-limits 90:50:3: STOP must be >= START"),
            std::string::npos);
  EXPECT_NE(message("0:50:3").find("every limit must be > 0"), std::string::npos);
  EXPECT_NE(message("50:90").find("START:STOP:COUNT"), std::string::npos);
  EXPECT_NE(message("50:x:3").find("'x' is not a number"), std::string::npos);
}

}  // namespace
}  // namespace paa
