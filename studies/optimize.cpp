// optimize.cpp: the design optimisation job (studies/optimize.h states its steps). Each step is
// one function over the result being built; nothing here writes a file or to stderr.
#include "studies/optimize.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/config.h"
#include "core/text.h"
#include "core/timer.h"
#include "core/version.h"
#include "studies/work_estimate.h"

namespace paa {

StageSettings optimizer_stage_settings(GlobalAlgorithm global, unsigned long seed, long evaluations,
                                       long adaptive_evaluations) {
  StageSettings s;
  OptimizerSettings& f = s.fixed;
  f.global_algorithm = global;
  f.seed = seed;
  f.global_evaluations = evaluations;
  f.local_evaluations = std::max<long>(1, evaluations / 5);
  OptimizerSettings& d = s.adaptive;
  d = f;
  d.global_evaluations = adaptive_evaluations;
  d.local_evaluations = std::max<long>(1, adaptive_evaluations / 3);
  // Assumption: three adaptive starts (the fixed mode's four cost ~70x less each: the inner
  // search per speed); measured on the default problem, see results/optimize/report.md
  // "Multistart".
  d.starts = kAdaptiveStarts;
  return s;
}

namespace {

// Evaluations of the fixed and adaptive stages (adaptive evaluations cost ~70x more
// simulations each: the inner search per speed).
void choose_settings(const OptimizeSpec& spec, const JobContext& context, OptimizeResult* out) {
  const StageSettings s =
      optimizer_stage_settings(spec.global, spec.seed, spec.evaluations, spec.adaptive_evaluations);
  out->fixed_settings = s.fixed;
  out->adaptive_settings = s.adaptive;
  out->fixed_settings.stop = out->adaptive_settings.stop = context.cancel;
}

// The settings of one optimisation run labelled `label`: every evaluation passed to the
// context's sink, and (resume) taken from its log when it holds it.
OptimizerSettings logged_settings(const JobContext& context, const std::string& label,
                                  const OptimizerSettings& s) {
  OptimizerSettings logged = s;
  EvaluationSink* sink = context.evaluation_sink;
  if (sink == nullptr) return logged;
  logged.on_evaluation = [sink, label](const EvaluationRecord& r) { sink->append(label, r); };
  logged.replay = [sink, label](const EvaluationRecord& request, const std::vector<int>& free,
                                EvaluationRecord* out) {
    return sink->replay(label, request, free, out);
  };
  logged.replay_rejected = [sink, label](const EvaluationRecord& request, const std::string& why) {
    sink->rejected(label, request, why);
  };
  return logged;
}

// One optimisation run of one mode, with its progress stage and every evaluation passed to the
// context's sink.
ModeOptimizer mode_optimizer(const JobContext& context) {
  return [&context](const std::string& label, const DesignEvaluator& e, ThresholdMode mode,
                    const OptimizerSettings& s) {
    const std::string stage = "optimize " + label;
    OptimizationResult r = optimize_design(e, mode, logged_settings(context, label, s),
                                           [&context, stage](const ProgressInfo& p) {
                                             context.report(stage, p.evaluation, p.budget);
                                           });
    context.say(fmt::format("  {}: objective {:.6g} ({}), {} evaluations, {} simulations, {:.1f} s",
                            label, r.evaluation.objective,
                            r.evaluation.feasible ? "feasible" : "infeasible", r.evaluations,
                            r.simulations, r.wall_time));
    return r;
  };
}

GlobalComparisonRun comparison_run(const OptimizationResult& r) {
  GlobalComparisonRun c;
  c.global_algorithm = r.global_algorithm;
  c.seed = r.seed;
  c.objective = r.evaluation.objective;
  c.feasible = r.evaluation.feasible;
  for (const HistoryEntry& h : r.history) {
    if (h.stage != "global") break;
    c.best_after_global = h.best_objective;
    c.best_after_global_feasible = h.best_feasible;
  }
  c.evaluations = r.evaluations;
  c.simulations = r.simulations;
  c.too_many_switches = r.too_many_switches;
  c.wall_time = r.wall_time;
  return c;
}

// The global stage measured: the fixed mode again with the other algorithms, same budgets and
// seed (why the default is what it is; see optim/nlopt_driver.h). Stochastic algorithms at
// three seeds (seed, seed + 1, seed + 2); DIRECT-L is deterministic (one run). False when
// cancelled.
bool compare_global_algorithms(const OptimizeSpec& spec, const JobContext& context,
                               const DesignEvaluator& compare_ev, OptimizeResult* out) {
  const RobustOptimization& robust = out->robust;
  out->comparison.push_back(comparison_run(robust.robust ? robust.nominal_fixed : robust.fixed));
  if (!spec.compare_global) return true;
  const char* const stage = "optimize: global algorithms compared";
  long compared = 0;
  for (GlobalAlgorithm g :
       {GlobalAlgorithm::kDirectL, GlobalAlgorithm::kIsres, GlobalAlgorithm::kCrs2}) {
    const int runs = g == GlobalAlgorithm::kDirectL ? 1 : 3;
    for (int k = 0; k < runs; ++k) {
      OptimizerSettings other = out->fixed_settings;
      other.global_algorithm = g;
      other.seed = spec.seed + k;
      if (g == out->fixed_settings.global_algorithm && other.seed == out->fixed_settings.seed)
        continue;
      context.say(fmt::format("  comparing the global stage: fixed mode with {}, seed {}",
                              global_algorithm_name(g), other.seed));
      const std::string label =
          fmt::format("global comparison, {}, seed {}", global_algorithm_name(g), other.seed);
      out->comparison.push_back(comparison_run(optimize_design(
          compare_ev, ThresholdMode::kFixed, logged_settings(context, label, other))));
      if (context.cancelled()) return false;
      context.report(stage, ++compared, 6);  // six runs of the fixed mode in all
    }
  }
  return true;
}

// The paper's device on the same impacts (its friction: the problem's).
void evaluate_paper_device(const DesignEvaluator& paper_ev, OptimizeResult* out) {
  const Config paper = default_config();
  out->paper_point = {paper.device.geometry.volume_C0, paper.device.geometry.volume_D0,
                      paper.initial.pressure_C,        paper.device.valve_area,
                      paper.controller.force_ref,      paper.controller.hysteresis};
  out->paper_own = paper_ev.evaluate_fixed(out->paper_point);
  out->paper_best_point = out->paper_point;
  out->paper_fixed = paper_ev.best_shared_force_ref(out->paper_point, &out->paper_best_point);
  out->paper_adaptive = paper_ev.evaluate_adaptive(out->paper_point);
}

DesignProblem paper_device_problem(const DesignProblem& problem) {
  DesignProblem p = problem;
  p.base = default_config();
  p.base.device.friction = problem.base.device.friction;
  return p;
}

// The robust checks on CVODE (worst cases, samples), robust problems only.
void check_robust_designs(const OptimizeSpec& spec, const JobContext& context,
                          OptimizeResult* out) {
  const RobustOptimization& robust = out->robust;
  if (!robust.robust) return;
  context.say(
      fmt::format("paa optimize: checking on CVODE at the worst cases and on {} samples (seed {})",
                  spec.samples, spec.seed));
  const int threads = static_cast<int>(context.threads);
  const OptimizationResult& f = robust.fixed;
  const OptimizationResult& d = robust.adaptive;
  out->fixed_check = check_design(robust.problem, f.point, f.force_refs, robust.fixed_worst,
                                  spec.samples, spec.seed, threads);
  out->adaptive_check = check_design(with_schedule(robust.problem, d), d.point, d.force_refs,
                                     robust.adaptive_worst, spec.samples, spec.seed, threads);
}

// The Ipopt bound at the top speed on one hardware, with the relay as built on the same impact
// (the centre case, not the envelope over the uncertainty; issue 12).
BoundRun bound_run(const std::string& name, const DesignProblem& prob, DesignPoint x,
                   double force_ref, const ValveBoundSettings& bs) {
  const double v_top = prob.speeds.back();
  x[kVarForceRef] = force_ref;
  DesignProblem centre = prob;
  centre.cases.clear();
  BoundRun b;
  b.hardware = name;
  b.force_ref = force_ref;
  b.relay = DesignEvaluator(centre, 1).evaluate_speed(x, v_top);
  const double tb = now_seconds();
  b.bound = valve_control_bound(design_scenario(prob, x, v_top), bs);
  b.wall_time = now_seconds() - tb;
  return b;
}

// The Ipopt bound for each design's hardware and the paper's device; the collocation error
// estimated by the adaptive hardware's bound at half the intervals.
void compute_bounds(const OptimizeSpec& spec, const DesignProblem& paper_problem,
                    OptimizeResult* out) {
  if (!spec.bound) return;
  const DesignProblem& problem = out->robust.problem;
  const OptimizationResult& f = out->robust.fixed;
  const OptimizationResult& d = out->robust.adaptive;
  ValveBoundSettings bs;
  bs.intervals = spec.bound_intervals;
  bs.stroke_limit = problem.stroke_limit;
  out->bounds.push_back(bound_run("fixed design", problem, f.point, f.force_refs.back(), bs));
  out->bounds.push_back(bound_run("adaptive design", problem, d.point, d.force_refs.back(), bs));
  out->bounds.push_back(bound_run("paper device", paper_problem, out->paper_point,
                                  out->paper_point[kVarForceRef], bs));
  DesignPoint xh = d.point;
  xh[kVarForceRef] = d.force_refs.back();
  ValveBoundSettings half = bs;
  half.intervals = std::max(10, bs.intervals / 2);
  out->half_intervals = half.intervals;
  out->half_bound = valve_control_bound(design_scenario(problem, xh, problem.speeds.back()), half);
}

// One speed of a design re-simulated (fast path, the problem's rtol) with 500 samples over the
// impact.
Trajectory force_stroke_curve(const DesignProblem& problem, const DesignPoint& x, double force_ref,
                              double speed) {
  DesignPoint xi = x;
  xi[kVarForceRef] = force_ref;
  const Scenario sc = design_scenario(problem, xi, speed);
  SimulationOptions opt;
  opt.settings.rtol = problem.rtol;
  opt.max_valve_switches = problem.switch_cap();
  const SimulationResult first = simulate(sc, opt);
  opt.output_interval = std::max(1e-7, (first.t_end - first.t_start) / 500.0);
  Trajectory traj;
  simulate(sc, opt, &traj);
  return traj;
}

void compute_curves(OptimizeResult* out) {
  const DesignProblem& problem = out->robust.problem;
  const OptimizationResult& f = out->robust.fixed;
  const OptimizationResult& d = out->robust.adaptive;
  for (size_t i = 0; i < problem.speeds.size(); ++i) {
    const double v = problem.speeds[i];
    out->fixed_curves.push_back(force_stroke_curve(problem, f.point, f.force_refs[i], v));
    out->adaptive_curves.push_back(force_stroke_curve(problem, d.point, d.force_refs[i], v));
  }
}

// The cost: every counted simulation, the switch-cap hits, the mean fast-path time.
void count_cost(const DesignEvaluator& compare_ev, const DesignEvaluator& paper_ev,
                const DesignEvaluator& cvode_ev, OptimizeResult* out) {
  const RobustOptimization& robust = out->robust;
  out->simulations = robust.simulations + compare_ev.counters().simulations +
                     paper_ev.counters().simulations + cvode_ev.counters().simulations +
                     out->ideal.simulations + out->fixed_check.cvode_worst.runs +
                     out->fixed_check.samples.runs + out->adaptive_check.cvode_worst.runs +
                     out->adaptive_check.samples.runs;
  out->capped = robust.fixed.too_many_switches + robust.adaptive.too_many_switches +
                compare_ev.counters().too_many_switches + paper_ev.counters().too_many_switches;
  out->fast_runs = paper_ev.counters().simulations + compare_ev.counters().simulations;
  // [us] threads counted separately; inflated when other processes share the cores.
  out->mean_sim_us =
      static_cast<double>(paper_ev.counters().microseconds + compare_ev.counters().microseconds) /
      std::max<long>(1, out->fast_runs);
}

}  // namespace

const char* optimize_status_name(OptimizeStatus status) {
  switch (status) {
    case OptimizeStatus::kDone:
      return "ok";
    case OptimizeStatus::kNoFeasibleDesign:
      return "no_feasible_design";
    case OptimizeStatus::kInfeasibleProblem:
      return "infeasible_problem";
    case OptimizeStatus::kCancelled:
      return "cancelled";
  }
  PAA_CHECK(false, "unknown OptimizeStatus");
  return "";
}

OptimizeSpec read_optimize(const std::string& path, const Overrides& overrides) {
  OptimizeSpec spec;
  spec.problem = load_design_problem_or(path, overrides, default_design_problem);
  return spec;
}

OptimizeSpec read_optimize_text(std::string_view toml_text, const std::string& source,
                                const std::string& base_dir) {
  OptimizeSpec spec;
  spec.problem = parse_design_problem(toml_text, source, base_dir);
  return spec;
}

OptimizeWork optimize_work(const DesignProblem& problem, const OptimizerSettings& fixed,
                           const OptimizerSettings& adaptive, bool compare_global) {
  const OptimizerSettings &f = fixed, &d = adaptive;
  const double speeds = static_cast<double>(problem.speeds.size());
  // Robust (issue 12): the nominal round, the ideal relay's and about 6 working cases in one
  // robust round (assumption), 7 optimisations in all; else 1 (+1 for the ideal relay). The
  // adaptive mode's inner search: ~70 runs per speed.
  const double rounds = problem.uncertainty.empty() ? 2.0 : 8.0;
  OptimizeWork w;
  w.simulations =
      speeds *
      (static_cast<double>(evaluation_budget(f, ThresholdMode::kFixed)) *
           (rounds + (compare_global ? 6 : 0)) +  // the comparison: 6 fixed runs
       70.0 * rounds * static_cast<double>(evaluation_budget(d, ThresholdMode::kAdaptive)));
  DesignPoint middle;
  for (int i = 0; i < kNumDesignVariables; ++i)
    middle[i] = 0.5 * (problem.bounds[i].min + problem.bounds[i].max);
  SimulationOptions probe;
  probe.settings.rtol = problem.rtol;
  w.seconds_per_run =
      time_one_simulation(design_config(problem, middle, problem.speeds.back()), probe);
  return w;
}

void check_optimize_work(const OptimizeSpec& spec, unsigned threads, bool force,
                         const std::string& command) {
  const StageSettings stages =
      optimizer_stage_settings(spec.global, spec.seed, spec.evaluations, spec.adaptive_evaluations);
  const OptimizeWork w =
      optimize_work(spec.problem, stages.fixed, stages.adaptive, spec.compare_global);
  const unsigned n_threads = threads == 0 ? std::thread::hardware_concurrency() : threads;
  check_work(command, w.simulations, w.seconds_per_run, static_cast<int>(std::max(1u, n_threads)),
             force);
}

OptimizeResult run_optimize(const OptimizeSpec& spec, const JobContext& context) {
  const double t_start = now_seconds();
  OptimizeResult out;
  out.spec = spec;
  out.threads = context.threads == 0 ? std::thread::hardware_concurrency() : context.threads;
  out.robust.problem = spec.problem;
  out.reasons = infeasibility_reasons(spec.problem);
  if (!out.reasons.empty()) {
    out.status = OptimizeStatus::kInfeasibleProblem;
    return out;
  }
  auto cancelled = [&out, &context] {
    if (context.cancelled()) out.status = OptimizeStatus::kCancelled;
    return context.cancelled();
  };
  choose_settings(spec, context, &out);
  const ModeOptimizer run_mode = mode_optimizer(context);
  out.robust = optimize_robust(spec.problem, out.fixed_settings, out.adaptive_settings,
                               context.threads, run_mode, spec.robust_rounds);
  if (cancelled()) return out;
  const DesignProblem& problem = out.robust.problem;
  // The global-stage comparison and the schedule at the centre run on the nominal problem.
  DesignProblem nominal_problem = problem;
  nominal_problem.cases.clear();
  const DesignEvaluator compare_ev(nominal_problem, context.threads, IntegratorKind::kFast);
  // (cancelled() first of both: it sets the status.)
  const bool compared = compare_global_algorithms(spec, context, compare_ev, &out);
  if (cancelled() || !compared) return out;

  const DesignProblem paper_problem = paper_device_problem(problem);
  const DesignEvaluator paper_ev(paper_problem, context.threads, IntegratorKind::kFast);
  evaluate_paper_device(paper_ev, &out);

  const OptimizationResult& fixed_r = out.robust.fixed;
  const OptimizationResult& adaptive_r = out.robust.adaptive;
  const DesignEvaluator cvode_ev(problem, context.threads, IntegratorKind::kCvode);
  out.fixed_cvode = cvode_ev.evaluate_fixed(fixed_r.point);
  out.adaptive_cvode = cvode_ev.evaluate_schedule(adaptive_r.point, adaptive_r.force_refs);
  if (cancelled()) return out;
  check_robust_designs(spec, context, &out);
  // What `paa simulate design_adaptive.toml --speeds` reproduces (the centre's mass and the
  // schedule).
  out.adaptive_nominal = compare_ev.evaluate_schedule(adaptive_r.point, adaptive_r.force_refs);
  if (spec.ideal) {
    out.ideal = compare_ideal_relay(problem, fixed_r, adaptive_r, out.fixed_settings,
                                    out.adaptive_settings, context.threads, run_mode);
    if (cancelled()) return out;
  }
  compute_bounds(spec, paper_problem, &out);
  compute_curves(&out);
  count_cost(compare_ev, paper_ev, cvode_ev, &out);
  out.status = out.any_feasible() ? OptimizeStatus::kDone : OptimizeStatus::kNoFeasibleDesign;
  out.wall_time = now_seconds() - t_start;
  return out;
}

std::string optimize_log_key(const OptimizeSpec& spec) {
  Fnv64 f;
  f.add(std::string("paa-optimize-log/1 version " PAA_VERSION " program ") + program_hash() + "\n");
  f.add(design_problem_toml(spec.problem));
  f.add(fmt::format(
      "seed {} evaluations {} adaptive {} global {} bound {} intervals {} compare {} samples {} "
      "rounds {} ideal {}\n",
      spec.seed, spec.evaluations, spec.adaptive_evaluations, global_algorithm_name(spec.global),
      spec.bound, spec.bound_intervals, spec.compare_global, spec.samples, spec.robust_rounds,
      spec.ideal));
  return f.hex();
}

}  // namespace paa
