#include "studies/tradeoffs.h"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "core/input_error.h"
#include "core/text.h"
#include "core/timer.h"
#include "optim/robust_design.h"
#include "studies/optimize.h"
#include "studies/work_estimate.h"

namespace paa {

namespace {

const char* axis_name(TradeoffAxis axis) { return kTradeoffAxisNames.name(axis); }

TradeoffMode mode_of(const OptimizationResult& r, bool robust, bool worst_cases_hold) {
  TradeoffMode m;
  m.optimised = true;
  m.feasible = r.evaluation.feasible;
  // A robust design holds when its fast-path worst cases keep every limit too; a nominal one
  // when the optimiser's best keeps them (there is nothing else to check).
  m.holds = m.feasible && (!robust || worst_cases_hold);
  m.objective = m.own_objective = r.evaluation.objective;
  m.point = r.point;
  m.force_refs = r.force_refs;
  m.evaluation = r.evaluation;
  return m;
}

TradeoffPoint optimise_point(const TradeoffSpec& spec, unsigned threads, TradeoffAxis axis,
                             double limit) {
  const double t0 = now_seconds();
  TradeoffPoint pt;
  pt.axis = axis;
  pt.limit = limit;
  pt.problem = spec.problem;
  if (axis == TradeoffAxis::kDeceleration)
    pt.problem.deceleration_limit = limit;
  else
    pt.problem.stroke_limit = limit;
  pt.infeasible = infeasibility_reasons(pt.problem);
  if (!pt.infeasible.empty()) return pt;
  // As paa optimize optimises (studies/optimize_command.cpp): the same stages, budgets and
  // seed, without its progress bars and evaluation log.
  const ModeOptimizer run_mode = [](const std::string&, const DesignEvaluator& evaluator,
                                    ThresholdMode mode, const OptimizerSettings& settings) {
    return optimize_design(evaluator, mode, settings);
  };
  const RobustOptimization r =
      optimize_robust(pt.problem, spec.fixed, spec.adaptive, threads, run_mode, spec.robust_rounds);
  pt.problem = r.problem;  // with the working set its designs were optimised on
  pt.fixed = mode_of(r.fixed, r.robust, r.fixed_holds);
  pt.adaptive = mode_of(r.adaptive, r.robust, r.adaptive_holds);
  pt.wall_time = now_seconds() - t0;
  return pt;
}

// The tighter limits' designs on each looser point of the same axis (TradeoffMode::carried_from):
// the curve of the best design against a limit is then monotone, as the physics says it is.
void carry_tighter_designs(TradeoffResult* r, unsigned threads) {
  for (TradeoffPoint& k : r->points) {
    if (!k.infeasible.empty()) continue;
    const DesignEvaluator evaluator(k.problem, threads, IntegratorKind::kFast);
    for (const bool adaptive : {false, true}) {
      TradeoffMode& to = adaptive ? k.adaptive : k.fixed;
      double best_own = 0.0;  // the checked design's own objective (at its tighter limit)
      for (const TradeoffPoint& j : r->points) {
        if (j.axis != k.axis || !(j.limit < k.limit)) continue;
        const TradeoffMode& from = adaptive ? j.adaptive : j.fixed;
        if (!from.holds) continue;
        const DesignEvaluation e = adaptive
                                       ? evaluator.evaluate_schedule(from.point, from.force_refs)
                                       : evaluator.evaluate_fixed(from.point);
        if (to.checked_from == 0.0 || from.own_objective > best_own) {
          best_own = from.own_objective;
          to.checked_from = j.limit;
          to.checked_feasible = e.feasible;
          to.checked_objective = e.objective;
        }
        if (!e.feasible || (to.feasible && !(e.objective > to.objective))) continue;
        to.feasible = to.holds = true;  // it held at the tighter limit's worst cases
        to.objective = e.objective;
        to.point = from.point;
        to.force_refs = from.force_refs;
        to.evaluation = e;
        to.carried_from = j.limit;
      }
    }
  }
}

std::string mode_line(const TradeoffMode& m) {
  if (!m.feasible) return "no feasible design";
  return fmt::format("{:.4f}{}", m.objective, m.holds ? "" : " (worst case breaks a limit)");
}

}  // namespace

std::vector<double> parse_limit_range(const std::string& text, const std::string& flag,
                                      double scale) {
  std::vector<double> values = parse_start_stop_count(text, flag);
  for (double& v : values) {
    if (!(v > 0.0)) throw InputError(flag + " " + text, "every limit must be > 0");
    v *= scale;
  }
  return values;
}

void check_tradeoffs_work(const TradeoffSpec& spec, unsigned threads, bool force) {
  const OptimizeWork w = optimize_work(spec.problem, spec.fixed, spec.adaptive, false);
  const double points =
      static_cast<double>(spec.deceleration_limits.size() + spec.stroke_limits.size());
  const unsigned n_threads = threads == 0 ? std::thread::hardware_concurrency() : threads;
  check_work("paa tradeoffs", points * w.simulations, w.seconds_per_run,
             static_cast<int>(std::max(1u, n_threads)), force);
}

TradeoffResult run_tradeoffs(const TradeoffSpec& spec, const JobContext& context) {
  const double t0 = now_seconds();
  TradeoffResult result;
  result.seed = spec.fixed.seed;
  result.source = spec.problem.source;
  result.input = spec.problem.base;
  const size_t total = spec.deceleration_limits.size() + spec.stroke_limits.size();
  auto run = [&](TradeoffAxis axis, double limit, const std::string& shown) {
    if (context.cancelled()) {
      result.cancelled = true;
      return;
    }
    result.points.push_back(optimise_point(spec, context.resolved_threads(), axis, limit));
    const TradeoffPoint& pt = result.points.back();
    // The progress of a long run (one point takes 10 s to minutes): done, elapsed, left, in
    // the point's log line (a terminal bar would be ended by each log line).
    const double elapsed = now_seconds() - t0;
    const size_t done = result.points.size();
    const std::string eta =
        fmt::format("{:.0f} s elapsed, about {:.0f} s left", elapsed,
                    elapsed / static_cast<double>(done) * static_cast<double>(total - done));
    if (!pt.infeasible.empty()) {
      context.say(fmt::format("[{}/{}] {} {}: infeasible before optimising ({}); {}", done, total,
                              axis_name(axis), shown, pt.infeasible.front(), eta));
    } else {
      context.say(fmt::format("[{}/{}] {} {}: fixed {}, adaptive {}, {:.1f} s; {}", done, total,
                              axis_name(axis), shown, mode_line(pt.fixed), mode_line(pt.adaptive),
                              pt.wall_time, eta));
    }
  };
  for (double a : spec.deceleration_limits)
    run(TradeoffAxis::kDeceleration, a, fmt::format("{:.4g} g", a / kStandardGravity));
  for (double s : spec.stroke_limits)
    run(TradeoffAxis::kStroke, s, fmt::format("{:.4g} mm", s * 1e3));
  if (!result.cancelled) carry_tighter_designs(&result, context.resolved_threads());
  result.wall_time = now_seconds() - t0;
  return result;
}

}  // namespace paa
