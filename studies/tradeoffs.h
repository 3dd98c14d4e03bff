// tradeoffs.h: `paa tradeoffs` (issue 12 item 4), what each limit buys: the best fixed and
// adaptive designs of a problem against its deceleration limit and against its stroke limit.
//
// Each point is the problem with one limit replaced, optimised exactly as `paa optimize`
// optimises it (optim/robust_design.h optimize_robust: the nominal round, then the robust
// rounds over the problem's [uncertainty]; the same budgets, algorithm and seed at every
// point), so the objective is the worst-case smallest absorbed fraction over speeds and
// uncertainty (problem objective min_absorbed) and `holds` says whether its fast-path worst
// cases keep every limit. A limit that no design can meet (design_problem.h
// infeasibility_reasons, e.g. a deceleration below v^2/(2 s)) is a point with its reason and
// no optimisation.
//
// run_tradeoffs computes (no files, no stderr; threads, progress, a log line per point and
// cancel, between points, through the JobContext); app/tradeoffs_report.h write_tradeoffs writes
// DIR/tradeoffs.csv (one row per point and mode, SI units in the column names), tradeoffs.md,
// tradeoffs_deceleration.png, tradeoffs_stroke.png and designs/<axis>_<value>_<mode>.toml (each a
// config `paa simulate` runs, the adaptive one with its [controller.force_ref_schedule]).
#pragma once

#include <string>
#include <vector>

#include "core/names.h"
#include "optim/design_problem.h"
#include "optim/nlopt_driver.h"
#include "studies/job_context.h"

namespace paa {

enum class TradeoffAxis { kDeceleration, kStroke };
// The limit each axis varies, by its [problem] key (the log lines and tradeoffs.json).
constexpr NameTable<TradeoffAxis, 2> kTradeoffAxisNames{{{
    {TradeoffAxis::kDeceleration, "deceleration_limit"},
    {TradeoffAxis::kStroke, "stroke_limit"},
}}};

struct TradeoffSpec {
  DesignProblem problem;
  std::vector<double> deceleration_limits;  // [m/s^2]
  std::vector<double> stroke_limits;        // [m], each <= the device's stroke
  OptimizerSettings fixed, adaptive;        // as paa optimize's stages (seed included)
  int robust_rounds = 2;
  std::vector<std::string> warnings;  // the problem's (its device tables' plausibility)
};

struct TradeoffMode {
  bool optimised = false;  // false: the limit is infeasible before optimising
  bool feasible = false;   // the optimiser's best keeps every limit on the working set
  bool holds = false;      // and its fast-path worst cases too (robust problems)
  double objective = 0.0;  // [-] worst-case smallest absorbed fraction
  DesignPoint point{};
  std::vector<double> force_refs;  // [N] per speed (fixed: all equal)
  // The design's evaluation on the point's working set (TradeoffPoint::problem, its cases):
  // the optimiser's best, or the carried design's there. Fixed: evaluate_fixed(point);
  // adaptive: evaluate_schedule(point, force_refs), each speed's force_ref given to the relay
  // (no [controller.force_ref_schedule], so controller.speed_error does not act).
  DesignEvaluation evaluation;
  // A looser limit admits every design a tighter one does (the same worst cases, a larger
  // margin): when the design of a tighter limit of the same axis, evaluated on this point's
  // problem, beats this point's own optimum, it is this point's design. carried_from is that
  // limit ([m/s^2] or [m]; 0: the point's own optimum), own_objective what the point's own
  // optimisation reached.
  double carried_from = 0.0;
  double own_objective = 0.0;
  // The best tighter design of the axis that holds (by its own objective), evaluated on this
  // point's problem (its working set of worst cases, which differs from the tighter point's):
  // its limit (0: none checked), whether it keeps every limit here, and its objective here.
  double checked_from = 0.0;
  bool checked_feasible = false;
  double checked_objective = 0.0;
};

struct TradeoffPoint {
  TradeoffAxis axis = TradeoffAxis::kDeceleration;
  double limit = 0.0;                   // [m/s^2] or [m]
  std::vector<std::string> infeasible;  // infeasibility_reasons (then no optimisation)
  TradeoffMode fixed, adaptive;
  double wall_time = 0.0;  // [s]
  // The problem of this point (the limit replaced), with the working set (problem.cases) its
  // designs were optimised and evaluated on (optimize_robust's last round).
  DesignProblem problem;
};

struct TradeoffResult {
  std::vector<TradeoffPoint> points;
  bool cancelled = false;  // the context's cancel was set: the points so far
  unsigned long seed = 0;
  std::string source;  // the problem's
  Config input;        // the problem's device tables (its provenance: file hash, --set)
  double wall_time = 0.0;
};

TradeoffResult run_tradeoffs(const TradeoffSpec& spec, const JobContext& context = {});

// The size before work (studies/work_estimate.h check_work): one optimisation per point
// (studies/optimize.h optimize_work, without the comparison of the global algorithms, which
// run_tradeoffs does not run) x the points; throws std::invalid_argument naming "paa tradeoffs"
// when the estimate is above 30 min on `threads` (0: every core) and !force. Assumed: every
// point costs what one optimisation of the problem does (an infeasible point costs nothing: an
// over-estimate when many are).
void check_tradeoffs_work(const TradeoffSpec& spec, unsigned threads, bool force);

// Its JSON (tradeoffs.json): app/tradeoffs_report.h to_json.

// "10:25:6" -> 6 values from 10 to 25 (COUNT >= 1; COUNT = 1 needs START = STOP), each times
// `scale` (g -> m/s^2, mm -> m). Throws InputError naming `flag`.
std::vector<double> parse_limit_range(const std::string& text, const std::string& flag,
                                      double scale);

}  // namespace paa
