// Tests of optim/nlopt_driver.h: a problem whose optimum is known (the ideal constant force),
// same seed same result, the CVODE check of a returned design, the history and progress.
#include "optim/nlopt_driver.h"

#include <gtest/gtest.h>
#include <nlopt.h>

#include <atomic>
#include <cmath>

namespace paa {
namespace {

// One impact at 5 m/s, 3 kg, stroke limit 0.09 m. The least peak deceleration that stops it
// within the stroke is the ideal rectangular force's a* = v^2 / (2 s) = 138.9 m/s^2 (MODEL.md
// 6). With the deceleration limit 5 % above a*, every feasible design has a force-stroke
// efficiency >= a* / a_lim = 0.952 and a peak deceleration in [a*, 1.05 a*]: finding one means
// the optimiser reached the analytic bound within 5 %.
DesignProblem near_ideal_problem(double margin_over_ideal) {
  DesignProblem p = default_design_problem();
  p.speeds = {5.0};
  const double ideal = 5.0 * 5.0 / (2 * p.stroke_limit);
  p.deceleration_limit = (1.0 + margin_over_ideal) * ideal;
  return p;
}

TEST(NloptDriver, AdaptiveReachesTheIdealForceWithinFivePercent) {
  constexpr double kOverIdeal = 0.05;  // the stated tolerance on a* = v^2/(2 s)
  const DesignProblem p = near_ideal_problem(kOverIdeal);
  const double ideal = 5.0 * 5.0 / (2 * p.stroke_limit);
  DesignEvaluator ev(p, 2);
  OptimizerSettings s;
  s.global_evaluations = 150;
  s.local_evaluations = 50;
  s.starts = 2;
  const OptimizationResult r = optimize_design(ev, ThresholdMode::kAdaptive, s);
  ASSERT_TRUE(r.evaluation.feasible) << "objective " << r.evaluation.objective;
  const SpeedEvaluation& e = r.evaluation.speeds.at(0);
  EXPECT_GE(e.figures.peak_deceleration.value(), ideal);  // nothing beats the ideal force
  EXPECT_LE(e.figures.peak_deceleration.value(), (1.0 + kOverIdeal) * ideal);
  EXPECT_LE(e.figures.stroke_used.value(), p.stroke_limit);
  EXPECT_GE(e.figures.force_stroke_efficiency.value(), 1.0 / (1.0 + kOverIdeal) - 1e-3);
  EXPECT_GT(e.figures.absorbed_fraction.value(), 0.9);
}

TEST(NloptDriver, SameSeedSameResult) {
  DesignProblem p = default_design_problem();
  p.speeds = {2.0, 4.0};
  OptimizerSettings s;
  s.global_algorithm = GlobalAlgorithm::kIsres;  // the stochastic one
  s.global_evaluations = 120;
  s.local_evaluations = 40;
  s.scan_evaluations = 40;
  s.seed = 7;
  DesignEvaluator ev(p, 2);
  const OptimizationResult a = optimize_design(ev, ThresholdMode::kFixed, s);
  const OptimizationResult b = optimize_design(ev, ThresholdMode::kFixed, s);
  EXPECT_EQ(a.point, b.point);
  EXPECT_EQ(a.evaluation.objective, b.evaluation.objective);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i) {
    ASSERT_EQ(a.history[i].objective, b.history[i].objective) << i;
  }
  // One thread gives the same run as two.
  DesignEvaluator serial(p, 1);
  const OptimizationResult c = optimize_design(serial, ThresholdMode::kFixed, s);
  EXPECT_EQ(a.point, c.point);
  // Another seed explores other points.
  s.seed = 8;
  const OptimizationResult d = optimize_design(ev, ThresholdMode::kFixed, s);
  bool differs = false;
  for (size_t i = 0; i < std::min(a.history.size(), d.history.size()); ++i) {
    differs = differs || a.history[i].objective != d.history[i].objective;
  }
  EXPECT_TRUE(differs);
}

// The returned design keeps every limit on the CVODE reference path (no safety margin there).
TEST(NloptDriver, ReturnedDesignKeepsTheLimitsOnCvode) {
  DesignProblem p = default_design_problem();
  p.speeds = {1.0, 3.0, 5.0};
  DesignEvaluator ev(p, 2);
  OptimizerSettings s;
  s.global_evaluations = 1500;
  s.local_evaluations = 300;
  s.scan_evaluations = 120;
  const OptimizationResult r = optimize_design(ev, ThresholdMode::kFixed, s);
  ASSERT_TRUE(r.evaluation.feasible);
  DesignEvaluator cvode(p, 2, IntegratorKind::kCvode);
  EXPECT_EQ(cvode.required_margin(), 0.0);
  const DesignEvaluation c = cvode.evaluate_fixed(r.point);
  EXPECT_TRUE(c.feasible);
  for (size_t i = 0; i < c.speeds.size(); ++i) {
    const SpeedEvaluation& e = c.speeds[i];
    EXPECT_EQ(e.status, Status::kOk);
    EXPECT_LE(e.figures.stroke_used.value(), p.stroke_limit);
    EXPECT_LE(e.figures.peak_deceleration.value(), p.deceleration_limit);
    EXPECT_LE(e.figures.peak_pressure.value(), p.pressure_limit);
    EXPECT_FALSE(e.figures.bottomed_out);
    // The paths agree far inside the safety margin (1e-4 relative).
    EXPECT_NEAR(e.figures.peak_deceleration.value(),
                r.evaluation.speeds[i].figures.peak_deceleration.value(),
                1e-5 * p.deceleration_limit);
  }
}

TEST(NloptDriver, HistoryAndProgressFollowEveryEvaluation) {
  DesignProblem p = default_design_problem();
  p.speeds = {3.0};
  DesignEvaluator ev(p, 1);
  OptimizerSettings s;
  s.global_evaluations = 50;
  s.local_evaluations = 20;
  s.scan_evaluations = 24;
  long calls = 0, last = 0;
  bool monotone = true;
  const OptimizationResult r =
      optimize_design(ev, ThresholdMode::kFixed, s, [&](const ProgressInfo& info) {
        ++calls;
        monotone = monotone && info.evaluation == last + 1;
        last = info.evaluation;
      });
  EXPECT_TRUE(monotone);
  EXPECT_EQ(calls, r.evaluations);
  EXPECT_EQ(static_cast<long>(r.history.size()), r.evaluations);
  EXPECT_LE(r.evaluations, evaluation_budget(s, ThresholdMode::kFixed));
  EXPECT_EQ(r.simulations, r.evaluations * static_cast<long>(p.speeds.size()));
  // The best-so-far objective of feasible entries never decreases.
  double best = -1e300;
  for (const HistoryEntry& h : r.history) {
    if (!h.best_feasible) continue;
    EXPECT_GE(h.best_objective, best);
    best = h.best_objective;
  }
}

// Multistart in both modes: the local stage starts from up to `starts` distinct best points of
// the global stage, each start's own best is reported (the spread of optima), no start beats
// the result, and the evaluations add up.
TEST(NloptDriver, BothModesStartFromDistinctPointsAndReportEachStartsBest) {
  DesignProblem p = default_design_problem();
  p.speeds = {3.0};
  DesignEvaluator ev(p, 2);
  OptimizerSettings s;
  s.global_evaluations = 60;
  s.local_evaluations = 12;
  s.scan_evaluations = 16;
  s.starts = 3;
  for (const ThresholdMode mode : {ThresholdMode::kFixed, ThresholdMode::kAdaptive}) {
    SCOPED_TRACE(mode == ThresholdMode::kFixed ? "fixed" : "adaptive");
    const OptimizationResult r = optimize_design(ev, mode, s);
    ASSERT_GE(r.starts.size(), 2u);
    ASSERT_LE(r.starts.size(), 3u);
    const DesignSpace space(p, mode == ThresholdMode::kAdaptive);
    long global = 0, local = 0;
    for (const HistoryEntry& h : r.history) global += h.stage == "global";
    for (size_t i = 0; i < r.starts.size(); ++i) {
      const StartResult& a = r.starts[i];
      local += a.evaluations;
      EXPECT_GT(a.evaluations, 0);
      // No start is better than the result (the run keeps the best of all).
      if (a.evaluation.feasible) {
        EXPECT_TRUE(r.evaluation.feasible);
        EXPECT_LE(a.evaluation.objective, r.evaluation.objective);
      }
      // The starts are distinct: more than 0.05 apart in the unit cube's max-norm.
      std::vector<double> ua(space.dimension()), ub(space.dimension());
      space.unit(a.start, ua.data());
      for (size_t j = 0; j < i; ++j) {
        space.unit(r.starts[j].start, ub.data());
        double d = 0.0;
        for (int k = 0; k < space.dimension(); ++k) d = std::max(d, std::abs(ua[k] - ub[k]));
        EXPECT_GT(d, 0.05);
      }
    }
    // Fixed mode adds one last force_ref scan of the best hardware after the starts.
    if (mode == ThresholdMode::kAdaptive) {
      EXPECT_EQ(global + local, r.evaluations);
    } else {
      EXPECT_LT(global + local, r.evaluations);
    }
  }
}

TEST(NloptDriver, StopFlagEndsEveryStageWithoutFurtherSimulations) {
  DesignProblem p = default_design_problem();
  p.speeds = {3.0};
  DesignEvaluator ev(p, 1);
  OptimizerSettings s;
  s.global_evaluations = 400;
  s.local_evaluations = 100;
  s.scan_evaluations = 40;
  std::atomic<bool> stop{false};
  s.stop = &stop;
  constexpr long kStopAfter = 7;  // evaluations before the flag is set
  const OptimizationResult r =
      optimize_design(ev, ThresholdMode::kFixed, s, [&](const ProgressInfo& info) {
        if (info.evaluation == kStopAfter) stop = true;
      });
  // Nothing is simulated once the flag is set: the global stage, the local starts and the scans
  // get the best evaluation so far instead.
  EXPECT_EQ(r.evaluations, kStopAfter);
  EXPECT_EQ(r.simulations, kStopAfter * static_cast<long>(p.speeds.size()));
  EXPECT_EQ(r.global_code, NLOPT_FORCED_STOP);
  // The result is the best of the evaluations made.
  EXPECT_EQ(r.evaluation.objective, r.history.back().best_objective);
}

TEST(DesignSpace, MapsTheUnitCubeOntoTheBounds) {
  const DesignProblem p = default_design_problem();
  const DesignSpace space(p, /*inner_force_ref=*/true);
  EXPECT_EQ(space.dimension(), 5);
  EXPECT_TRUE(space.log_scale(kVarValveArea));
  EXPECT_FALSE(space.log_scale(kVarInitialPressure));
  std::vector<double> u(5, 0.0), back(5);
  const DesignPoint lo = space.point(u.data());
  for (int i : space.free_variables()) EXPECT_DOUBLE_EQ(lo[i], p.bounds[i].min);
  std::fill(u.begin(), u.end(), 0.37);
  space.unit(space.point(u.data()), back.data());
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(back[k], 0.37, 1e-12);
}

}  // namespace
}  // namespace paa
