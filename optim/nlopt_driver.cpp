// nlopt_driver.cpp: global stage, COBYLA polish, force_ref scan (nlopt_driver.h).
#include "optim/nlopt_driver.h"

#include <nlopt.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/timer.h"

namespace paa {
namespace {

// NLopt's own table of names (nlopt_algorithm_from_string loops over it): our names are NLopt's.
nlopt_algorithm nlopt_global(GlobalAlgorithm a) {
  return nlopt_algorithm_from_string(global_algorithm_name(a));
}

// The run: every evaluation goes through here (history, best, progress, cache).
class Run {
 public:
  Run(const DesignEvaluator& ev, ThresholdMode mode, const OptimizerSettings& s,
      const ProgressCallback& progress)
      : ev_(ev),
        mode_(mode),
        nested_(mode == ThresholdMode::kAdaptive || s.nested_fixed),
        space_(ev.problem(), nested_),
        progress_(progress),
        stop_(s.stop),
        on_evaluation_(s.on_evaluation),
        replay_(s.replay),
        replay_rejected_(s.replay_rejected) {
    budget_ = evaluation_budget(s, mode);
  }
  // The NLopt stage running now (told to stop when stop_ is set), or null.
  void set_active(nlopt_opt opt) { active_ = opt; }

  const DesignSpace& space() const { return space_; }
  const DesignProblem& problem() const { return ev_.problem(); }

  // Evaluation of a physical point, cached on the last unit-cube point (COBYLA asks for the
  // objective and the constraints of the same x one after the other).
  const DesignEvaluation& evaluate_unit(const double* u) {
    const int n = space_.dimension();
    if (have_cache_ && std::equal(u, u + n, cache_x_.begin())) return cache_;
    cache_x_.assign(u, u + n);
    have_cache_ = true;
    DesignPoint x = space_.point(u);
    cache_ = evaluate_point(x);
    return cache_;
  }

  DesignEvaluation evaluate_point(const DesignPoint& x) {
    if (stop_ && stop_->load() && have_best_) {  // cancelled: no more simulations
      if (active_) nlopt_force_stop(active_);
      return best_;
    }
    EvaluationRecord logged;
    if (take_from_log(x, &logged)) {
      ev_.count_replayed(logged.simulations, logged.too_many_switches, logged.failures);
      record(logged.point, logged.evaluation, nullptr);
      return logged.evaluation;
    }
    const EvaluationCounters& c = ev_.counters();
    const long sims0 = c.simulations, cap0 = c.too_many_switches, fail0 = c.failures;
    EvaluationRecord made;
    made.point = x;
    if (mode_ == ThresholdMode::kAdaptive) {
      made.evaluation = ev_.evaluate_adaptive(x);
    } else if (nested_) {
      made.evaluation = ev_.best_shared_force_ref(x, &made.point);
    } else {
      made.evaluation = ev_.evaluate_fixed(x);
    }
    // Assumption (as before): one evaluation at a time on this evaluator (the driver's thread),
    // so the counters' change is this evaluation's.
    made.simulations = c.simulations - sims0;
    made.too_many_switches = c.too_many_switches - cap0;
    made.failures = c.failures - fail0;
    record(made.point, made.evaluation, &made);
    return made.evaluation;
  }
  bool nested() const { return nested_; }

  static double penalised(const DesignEvaluation& e) {
    return -e.objective + kPenaltyWeight * e.violation;
  }

  void set_stage(const std::string& stage) { stage_ = stage; }
  long evaluations() const { return evaluations_; }
  bool have_best() const { return have_best_; }
  const DesignPoint& best_point() const { return best_x_; }
  const DesignEvaluation& best() const { return best_; }
  std::vector<HistoryEntry>& history() { return history_; }
  // A segment of the run (one start of the local stage): its own best evaluation, beside the
  // run's.
  void begin_segment() {
    segment_have_ = false;
    segment_begin_ = evaluations_;
  }
  bool segment_have_best() const { return segment_have_; }
  const DesignPoint& segment_best_point() const { return segment_x_; }
  const DesignEvaluation& segment_best() const { return segment_best_; }
  long segment_evaluations() const { return evaluations_ - segment_begin_; }
  static bool is_better(const DesignEvaluation& a, const DesignEvaluation& b) {
    return better(a, b);
  }
  // The K best distinct points of the global stage by penalised objective (distinct: more
  // than `min_distance` apart in the max-norm of the unit cube).
  std::vector<DesignPoint> best_candidates(size_t k, double min_distance) const {
    std::vector<size_t> order(candidates_.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return candidates_[a].first < candidates_[b].first;
    });
    std::vector<DesignPoint> out;
    std::vector<std::vector<double>> units;
    for (size_t i : order) {
      if (out.size() >= k) break;
      std::vector<double> u(space_.dimension());
      space_.unit(candidates_[i].second, u.data());
      bool distinct = true;
      for (const auto& v : units) {
        double d = 0.0;
        for (size_t j = 0; j < u.size(); ++j) d = std::max(d, std::abs(u[j] - v[j]));
        distinct = distinct && d > min_distance;
      }
      if (!distinct) continue;
      units.push_back(u);
      out.push_back(candidates_[i].second);
    }
    return out;
  }

 private:
  static bool better(const DesignEvaluation& a, const DesignEvaluation& b) {
    if (a.feasible != b.feasible) return a.feasible;
    if (a.feasible) return a.objective > b.objective;
    if (a.violation != b.violation) return a.violation < b.violation;
    return a.objective > b.objective;
  }

  // `e` would become the run's or the current start's best.
  bool becomes_best(const DesignEvaluation& e) const {
    return !have_best_ || better(e, best_) || !segment_have_ || better(e, segment_best_);
  }

  // The logged record of the next evaluation, when the log holds it and it fits the run (see
  // OptimizerSettings::replay); a record that does not fit is rejected (the run diverged).
  bool take_from_log(const DesignPoint& x, EvaluationRecord* out) {
    if (!replay_ || replay_off_) return false;
    EvaluationRecord request;
    request.number = evaluations_ + 1;
    request.stage = stage_;
    request.point = x;
    if (!replay_(request, space_.free_variables(), out)) {
      replay_off_ = true;  // the log ends or diverges here: simulate from now on
      return false;
    }
    std::string why;
    if (out->number != request.number || out->stage != request.stage) {
      why = "another evaluation number or stage";
    } else {
      for (int i : space_.free_variables()) {
        if (std::bit_cast<uint64_t>(out->point[i]) != std::bit_cast<uint64_t>(x[i]))
          why = "another design";
      }
    }
    if (why.empty() && becomes_best(out->evaluation) && !out->best)
      why = "a record without every field that becomes a best here";
    if (why.empty()) return true;
    replay_off_ = true;
    if (replay_rejected_) replay_rejected_(request, why);
    return false;
  }

  // `made`: the record of a simulated evaluation (passed to on_evaluation); null: from the log.
  void record(const DesignPoint& x, const DesignEvaluation& e, EvaluationRecord* made) {
    ++evaluations_;
    const bool best = becomes_best(e);
    if (stage_ == "global") candidates_.emplace_back(penalised(e), x);
    if (!have_best_ || better(e, best_)) {
      best_ = e;
      best_x_ = x;
      have_best_ = true;
    }
    if (!segment_have_ || better(e, segment_best_)) {
      segment_best_ = e;
      segment_x_ = x;
      segment_have_ = true;
    }
    HistoryEntry h;
    h.evaluation = evaluations_;
    h.stage = stage_;
    h.objective = e.objective;
    h.violation = e.violation;
    h.best_objective = best_.objective;
    h.best_feasible = best_.feasible;
    history_.push_back(h);
    if (made != nullptr && on_evaluation_) {
      made->number = evaluations_;
      made->stage = stage_;
      made->best = best;
      on_evaluation_(*made);
    }
    if (progress_) {
      ProgressInfo p{mode_, stage_, evaluations_, budget_, best_.objective, best_.feasible};
      progress_(p);
    }
  }

  const DesignEvaluator& ev_;
  ThresholdMode mode_;
  bool nested_;
  DesignSpace space_;
  const ProgressCallback& progress_;
  const std::atomic<bool>* stop_;
  nlopt_opt active_ = nullptr;
  std::function<void(const EvaluationRecord&)> on_evaluation_;
  std::function<bool(const EvaluationRecord&, const std::vector<int>&, EvaluationRecord*)> replay_;
  std::function<void(const EvaluationRecord&, const std::string&)> replay_rejected_;
  bool replay_off_ = false;
  long budget_ = 0;
  long evaluations_ = 0;
  std::string stage_ = "global";
  bool have_cache_ = false;
  std::vector<double> cache_x_;
  DesignEvaluation cache_;
  bool have_best_ = false;
  DesignPoint best_x_{};
  DesignEvaluation best_;
  bool segment_have_ = false;
  long segment_begin_ = 0;
  DesignPoint segment_x_{};
  DesignEvaluation segment_best_;
  std::vector<HistoryEntry> history_;
  std::vector<std::pair<double, DesignPoint>> candidates_;  // global stage: (penalised, x)
};

double global_objective(unsigned n, const double* u, double* grad, void* data) {
  Run* run = static_cast<Run*>(data);
  return Run::penalised(run->evaluate_unit(u));
}

double local_objective(unsigned n, const double* u, double* grad, void* data) {
  return -static_cast<Run*>(data)->evaluate_unit(u).objective;
}

// c_j(u) = -margin_j <= 0 for every speed and limit (stroke, deceleration, pressure, valve
// switches); a failed run gives +1 on all four,
// a bottomed-out run at least the bottoming violation on the stroke.
void local_constraints(unsigned m, double* c, unsigned n, const double* u, double* grad,
                       void* data) {
  const DesignEvaluation& e = static_cast<Run*>(data)->evaluate_unit(u);
  for (size_t i = 0; i < e.speeds.size(); ++i) {
    const SpeedEvaluation& s = e.speeds[i];
    if (s.status != Status::kOk) {
      c[4 * i] = c[4 * i + 1] = c[4 * i + 2] = c[4 * i + 3] = 1.0;
      continue;
    }
    const double r = s.required_margin;
    c[4 * i] = r - s.margin_stroke + (s.figures.bottomed_out ? s.violation() : 0.0);
    c[4 * i + 1] = r - s.margin_deceleration;
    c[4 * i + 2] = r - s.margin_pressure;
    c[4 * i + 3] = -s.margin_switches;  // the switch limit itself (counted, no safety margin)
  }
}

}  // namespace

long evaluation_budget(const OptimizerSettings& s, ThresholdMode mode) {
  if (mode == ThresholdMode::kAdaptive)
    return s.global_evaluations + std::max(1, s.starts) * s.local_evaluations;
  if (s.nested_fixed) return s.global_evaluations + std::max(1, s.starts) * s.local_evaluations;
  return s.global_evaluations + std::max(1, s.starts) * (s.scan_evaluations + s.local_evaluations) +
         s.scan_evaluations;
}

DesignSpace::DesignSpace(const DesignProblem& problem, bool inner_force_ref)
    : bounds_(problem.bounds) {
  for (int i = 0; i < kNumDesignVariables; ++i) {
    if (inner_force_ref && i == kVarForceRef) continue;
    if (bounds_[i].free()) free_.push_back(i);
  }
}

bool DesignSpace::log_scale(int i) const {
  // Assumption: a variable whose bounds span a decade or more is searched on a log scale
  // (valve area, hysteresis, volume_D0 in the default problem).
  return bounds_[i].min > 0 && bounds_[i].max / bounds_[i].min >= 10.0;
}

DesignPoint DesignSpace::point(const double* u) const {
  DesignPoint x;
  for (int i = 0; i < kNumDesignVariables; ++i) x[i] = bounds_[i].min;
  // Adaptive: force_ref stays at its lower bound here; the evaluator replaces it per speed.
  for (size_t k = 0; k < free_.size(); ++k) {
    const int i = free_[k];
    const VariableBounds& b = bounds_[i];
    const double t = std::clamp(u[k], 0.0, 1.0);
    x[i] = log_scale(i) ? b.min * std::pow(b.max / b.min, t) : b.min + (b.max - b.min) * t;
    x[i] = std::clamp(x[i], b.min, b.max);
  }
  return x;
}

void DesignSpace::unit(const DesignPoint& x, double* u) const {
  for (size_t k = 0; k < free_.size(); ++k) {
    const int i = free_[k];
    const VariableBounds& b = bounds_[i];
    const double t = log_scale(i) ? std::log(x[i] / b.min) / std::log(b.max / b.min)
                                  : (x[i] - b.min) / (b.max - b.min);
    u[k] = std::clamp(t, 0.0, 1.0);
  }
}

namespace {

// COBYLA from x; returns NLopt's code.
int polish(Run& run, const DesignPoint& x, const OptimizerSettings& s) {
  const DesignProblem& problem = run.problem();
  const int n = run.space().dimension();
  std::vector<double> u(n), lower(n, 0.0), upper(n, 1.0);
  run.space().unit(x, u.data());
  run.set_stage("local");
  nlopt_srand(s.seed);
  nlopt_opt opt = nlopt_create(NLOPT_LN_COBYLA, n);
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_min_objective(opt, local_objective, &run);
  const unsigned m = static_cast<unsigned>(4 * problem.speeds.size());
  std::vector<double> tol(m, 0.0);
  if (problem.objective != Objective::kMaxSpeed) {
    nlopt_add_inequality_mconstraint(opt, m, local_constraints, &run, tol.data());
  }
  std::vector<double> step(n, s.local_initial_step);
  nlopt_set_initial_step(opt, step.data());
  nlopt_set_xtol_abs1(opt, s.local_xtol);
  nlopt_set_maxeval(opt, static_cast<int>(s.local_evaluations));
  double f = 0.0;
  run.set_active(opt);
  const int code = nlopt_optimize(opt, u.data(), &f);
  run.set_active(nullptr);
  nlopt_destroy(opt);
  return code;
}

// The objective is a sawtooth in force_ref with peaks a few newtons wide that neither stage
// resolves: scan force_ref with the hardware of x (uniform over the bounds and over the window
// where the ideal force lies at the top speed, then two finer rounds around the best).
// Returns the best point of the scan.
DesignPoint scan_force_ref(Run& run, DesignPoint x, const OptimizerSettings& s) {
  const DesignProblem& problem = run.problem();
  const VariableBounds fb = problem.bounds[kVarForceRef];
  if (!fb.free() || s.scan_evaluations < 8) return x;
  run.set_stage("scan");
  const long n_coarse = std::max<long>(2, (s.scan_evaluations - 16) / 2);
  const double v = problem.speeds.back();
  const double lo = std::clamp(problem.mass * v * v / (2 * problem.stroke_limit) -
                                   problem.base.device.friction - 3 * x[kVarHysteresis],
                               fb.min, fb.max);
  const double hi = std::clamp(
      problem.mass * problem.deceleration_limit - problem.base.device.friction + x[kVarHysteresis],
      fb.min, fb.max);
  DesignPoint best_x = x;
  DesignEvaluation best;
  bool have = false;
  auto try_f = [&](double f) {
    x[kVarForceRef] = std::clamp(f, fb.min, fb.max);
    DesignEvaluation e = run.evaluate_point(x);
    if (!have || Run::is_better(e, best)) {
      best = std::move(e);
      best_x = x;
      have = true;
    }
  };
  double spacing = (fb.max - fb.min) / (n_coarse - 1);
  for (long k = 0; k < n_coarse; ++k) try_f(fb.min + (fb.max - fb.min) * k / (n_coarse - 1));
  if (hi > lo) {
    for (long k = 0; k < n_coarse; ++k) try_f(lo + (hi - lo) * k / (n_coarse - 1));
    spacing = std::min(spacing, (hi - lo) / (n_coarse - 1));
  }
  for (int round = 0; round < 2; ++round) {
    const double centre = best_x[kVarForceRef];
    for (int k = 0; k < 8; ++k) try_f(centre - spacing + 2 * spacing * (k + 0.5) / 8);
    spacing /= 4;
  }
  return best_x;
}

}  // namespace

OptimizationResult optimize_design(const DesignEvaluator& ev, ThresholdMode mode,
                                   const OptimizerSettings& s, const ProgressCallback& progress) {
  const double t0 = now_seconds();
  const EvaluationCounters& counters = ev.counters();
  const long sims0 = counters.simulations, cap0 = counters.too_many_switches,
             fail0 = counters.failures;
  const DesignProblem& problem = ev.problem();
  Run run(ev, mode, s, progress);
  const int n = run.space().dimension();
  OptimizationResult result;
  result.mode = mode;
  result.seed = s.seed;
  result.global_algorithm = global_algorithm_name(s.global_algorithm);

  std::vector<double> u(n, 0.5), lower(n, 0.0), upper(n, 1.0);
  if (n == 0) {
    run.set_stage("single");
    run.evaluate_point(initial_point(problem));
  } else {
    // Global stage.
    if (s.global_evaluations > 0) {
      run.set_stage("global");
      nlopt_srand(s.seed);
      nlopt_opt opt = nlopt_create(nlopt_global(s.global_algorithm), n);
      nlopt_set_lower_bounds(opt, lower.data());
      nlopt_set_upper_bounds(opt, upper.data());
      nlopt_set_min_objective(opt, global_objective, &run);
      nlopt_set_maxeval(opt, static_cast<int>(s.global_evaluations));
      double f = 0.0;
      std::vector<double> x = u;
      run.set_active(opt);
      result.global_code = nlopt_optimize(opt, x.data(), &f);
      run.set_active(nullptr);
      nlopt_destroy(opt);
    }
    // Local stage(s): from each of the best distinct global points (fixed mode: after a
    // force_ref scan of its hardware), COBYLA with the limits as inequality constraints; each
    // start's own best is kept beside the run's (the spread of optima).
    const size_t starts = static_cast<size_t>(std::max(1, s.starts));
    std::vector<DesignPoint> begin = run.best_candidates(starts, 0.05);
    if (begin.empty() && run.have_best()) begin.push_back(run.best_point());
    for (const DesignPoint& start : begin) {
      run.begin_segment();
      DesignPoint x = start;
      if (mode == ThresholdMode::kFixed && !run.nested()) x = scan_force_ref(run, x, s);
      if (s.local_evaluations > 0) {
        const int code = polish(run, x, s);
        if (&start == &begin.front()) result.local_code = code;
      }
      if (!run.segment_have_best()) continue;  // cancelled before this start evaluated
      StartResult r;
      r.start = start;
      r.point = run.segment_best_point();
      r.evaluation = run.segment_best();
      r.evaluations = run.segment_evaluations();
      result.starts.push_back(std::move(r));
    }
  }
  // Fixed mode: a last force_ref scan with the best hardware.
  if (mode == ThresholdMode::kFixed && !run.nested() && run.have_best()) {
    scan_force_ref(run, run.best_point(), s);
  }

  result.point = run.best_point();
  result.evaluation = run.best();
  result.force_refs.clear();
  for (const SpeedEvaluation& e : result.evaluation.speeds)
    result.force_refs.push_back(e.force_ref);
  result.history = std::move(run.history());
  result.evaluations = run.evaluations();
  result.simulations = counters.simulations - sims0;
  result.too_many_switches = counters.too_many_switches - cap0;
  result.failures = counters.failures - fail0;
  result.wall_time = now_seconds() - t0;
  return result;
}

}  // namespace paa
