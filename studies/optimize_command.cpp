// optimize_command.cpp: `paa optimize [PROBLEM.toml] [--out DIR] [--seed N] [--evaluations N]`
//
// The design optimisation of issue 3. Inputs: a problem file ([problem] and [design] beside the
// device tables, optim/design_problem.h), or the built-in default (studies/optimize_default.toml
// is that default written out). Steps:
//   1. Pre-check (optim/design_problem.h infeasibility_reasons): a deceleration limit below the
//      ideal rectangular force's v_max^2 / (2 stroke_limit) (MODEL.md 6) cannot be met by any
//      design: message naming the limit and by how much, exit code 3, nothing written.
//   2. Fixed threshold: NLopt global stage (GN_DIRECT_L by default) on the penalised objective,
//      LN_COBYLA polish with the limits as inequality constraints, 1-D force_ref scan
//      (optim/nlopt_driver.h). Fast path (DOPRI5, rtol of the problem).
//   3. Adaptive threshold: the same stages over the hardware only; force_ref(v) per speed by
//      the inner 1-D search; the schedule is reported.
//   4. The paper's device (default_config(): MODEL.md table, p_init 0.5 MPa, dF 10 N) on the
//      same impacts with its F_ref = 600 N, with the best fixed threshold and adaptively.
//   5. Both designs re-simulated on the CVODE path (rtol 1e-9) and checked against every limit
//      (no safety margin there).
//   6. The Ipopt bound (optim/valve_optimal_control.h) at the top speed for the adaptive
//      hardware: the least peak deceleration of any valve opening u(t) in [0, 1].
// Outputs in DIR (default results/optimize): design.toml (fixed design, impact at the top
// speed; `paa simulate DIR/design.toml` runs it), design_adaptive.toml (adaptive hardware with
// the top speed's threshold; the schedule in its note and the report), report.md, report.json,
// speeds.csv, history_fixed.csv, history_adaptive.csv, evaluations.csv (every evaluation of
// every run with its design, appended as it goes), curves/*.csv and PNG plots. SI units in
// the files (the report's tables say where g, mm or MPa are shown).
// Exit codes: 0 done; 3 the problem is infeasible before optimising (nothing written);
// 4 no design kept every limit (the report is written, no design.toml).
#include "studies/optimize_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/config.h"
#include "core/timer.h"
#include "optim/design_problem.h"
#include "optim/nlopt_driver.h"
#include "optim/robust_design.h"
#include "optim/valve_optimal_control.h"
#include "studies/cli_checks.h"
#include "studies/commands.h"
#include "studies/io.h"
#include "studies/optimize_report_robust.h"
#include "studies/output_folder.h"
#include "studies/plots.h"
#include "studies/summary.h"
#include "studies/work_estimate.h"

namespace paa {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string fx(double v, int digits) { return fmt::format("{:.{}f}", v, digits); }

// A figure's margin exists where the figure does (core/figures.h): null otherwise.
json margin_json(double margin, const std::optional<double>& figure) {
  return figure ? json(margin) : json(nullptr);
}

// A figure in a Markdown cell with fixed digits, empty where undefined.
std::string fx(const std::optional<double>& v, double scale, int digits) {
  return figure_cell(v, scale, digits);
}

json speed_json(const SpeedEvaluation& e) {
  const ImpactFigures& f = e.figures;
  return json{{"speed", e.speed},
              {"force_ref", e.force_ref},
              {"status", outcome_name(e.outcome)},
              {"feasible", e.feasible},
              {"stroke_used", figure_json(f.stroke_used)},
              {"peak_deceleration", figure_json(f.peak_deceleration)},
              {"absorbed_fraction", figure_json(f.absorbed_fraction)},
              {"force_stroke_efficiency", figure_json(f.force_stroke_efficiency)},
              {"peak_pressure", figure_json(f.peak_pressure)},
              {"peak_force", figure_json(f.peak_force)},
              {"rebound_speed", figure_json(f.rebound_speed)},
              {"bottomed_out", f.bottomed_out},
              {"speed_at_end_stop", figure_json(f.speed_at_end_stop)},
              {"valve_switches", e.valve_switches},
              {"margin_stroke", margin_json(e.margin_stroke, f.stroke_used)},
              {"margin_deceleration", margin_json(e.margin_deceleration, f.peak_deceleration)},
              {"margin_pressure", margin_json(e.margin_pressure, f.peak_pressure)},
              {"margin_switches", e.margin_switches},
              {"mean_absorbed", e.mean_absorbed},
              {"cases", e.cases}};
}

json evaluation_json(const DesignEvaluation& ev) {
  json speeds = json::array();
  for (const SpeedEvaluation& e : ev.speeds) speeds.push_back(speed_json(e));
  return json{{"objective", ev.objective},
              {"violation", ev.violation},
              {"feasible", ev.feasible},
              {"speeds", speeds}};
}

json point_json(const DesignPoint& x, bool with_force_ref) {
  json j;
  for (int i = 0; i < kNumDesignVariables; ++i) {
    if (i == kVarForceRef && !with_force_ref) continue;
    j[design_variable_name(i)] = x[i];
  }
  return j;
}

// Per-speed table of one evaluation (units for a human).
std::string speed_table(const DesignEvaluation& ev) {
  MarkdownTable t({"v [m/s]", "F_ref [N]", "status", "stroke [mm]", "a_peak [g]", "absorbed",
                   "efficiency", "p_peak [MPa]", "switches", "margin stroke", "margin decel",
                   "margin pressure", "ok"});
  for (const SpeedEvaluation& e : ev.speeds) {
    const ImpactFigures& f = e.figures;
    // Undefined figures and their margins are empty cells (core/figures.h).
    auto margin = [](double m, const std::optional<double>& figure) {
      return figure ? fx(m, 5) : std::string();
    };
    t.add_row({fx(e.speed, 2), fx(e.force_ref, 1), outcome_name(e.outcome),
               fx(f.stroke_used, 1e3, 2), fx(f.peak_deceleration, 1.0 / kStandardGravity, 3),
               fx(f.absorbed_fraction, 1.0, 4), fx(f.force_stroke_efficiency, 1.0, 4),
               fx(f.peak_pressure, 1e-6, 3), std::to_string(e.valve_switches),
               margin(e.margin_stroke, f.stroke_used),
               margin(e.margin_deceleration, f.peak_deceleration),
               margin(e.margin_pressure, f.peak_pressure),
               e.feasible ? "yes" : (f.bottomed_out ? "bottomed out" : "no")});
  }
  return t.str();
}

std::string design_table(const DesignProblem& p, const OptimizationResult& fixed_r,
                         const OptimizationResult& adaptive_r) {
  MarkdownTable t({"variable", "unit", "min", "max", "fixed threshold", "adaptive threshold"});
  for (int i = 0; i < kNumDesignVariables; ++i) {
    const VariableBounds& b = p.bounds[i];
    t.add_row({design_variable_name(i), design_variable_unit(i), format_number(b.min),
               format_number(b.max), fmt::format("{:.6g}", fixed_r.point[i]),
               i == kVarForceRef ? "schedule below" : fmt::format("{:.6g}", adaptive_r.point[i])});
  }
  return t.str();
}

// History: "merit" = objective - kPenaltyWeight * violation clipped at -1 (so that the plot
// shows the feasible range), "best" = the best feasible objective so far, -1 before any.
std::string history_csv(const OptimizationResult& r) {
  CsvTable t({"evaluation", "stage", "objective", "violation", "merit", "best_objective",
              "best_feasible", "best"});
  for (const HistoryEntry& h : r.history) {
    t.add_row({std::to_string(h.evaluation), h.stage, format_number(h.objective),
               format_number(h.violation),
               format_number(std::max(-1.0, h.objective - kPenaltyWeight * h.violation)),
               format_number(h.best_objective), h.best_feasible ? "1" : "0",
               format_number(h.best_feasible ? h.best_objective : -1.0)});
  }
  return t.str();
}

// Re-simulates one speed of a design (fast path, the problem's rtol) with 500 samples over
// the impact into DIR/curves/NAME.csv (timeseries_csv columns).
void write_curve(const DesignProblem& problem, const DesignPoint& x, double force_ref, double speed,
                 const std::string& path) {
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
  write_file_atomic(path, timeseries_csv(traj));
}

std::string schedule_note(const OptimizationResult& r) {
  std::string s = "adaptive force_ref schedule [m/s -> N]:";
  for (const SpeedEvaluation& e : r.evaluation.speeds) {
    s += fmt::format(" {:.4g}->{:.6g}", e.speed, e.force_ref);
  }
  return s;
}

}  // namespace

int run_optimize(const OptimizeArgs& a) {
  const double t_start = now_seconds();
  // Not const: after the optimisation it holds the robust working set (optim/robust_design.h).
  DesignProblem problem = a.problem                ? *a.problem
                          : a.problem_path.empty() ? default_design_problem()
                                                   : load_design_problem(a.problem_path);
  if (!a.write_problem.empty()) {
    write_file_atomic(a.write_problem,
                      "# Design problem of `paa optimize` (optim/design_problem.h), written by\n"
                      "# `paa optimize" +
                          (a.problem_path.empty() ? std::string() : " " + a.problem_path) +
                          " --write-problem " + a.write_problem + "`. SI units.\n" +
                          design_problem_toml(problem));
    std::fprintf(stderr, "paa optimize: wrote %s\n", a.write_problem.c_str());
    return 0;
  }
  std::fprintf(stderr, "paa optimize: %s, seed %lu, global %s, %ld evaluations\n",
               problem.source.c_str(), a.seed, a.global.c_str(), a.evaluations);

  // 1. What no design can do.
  const std::vector<std::string> reasons = infeasibility_reasons(problem);
  if (!reasons.empty()) {
    for (const std::string& r : reasons) {
      std::fprintf(stderr, "paa optimize: infeasible problem %s: %s\n", problem.source.c_str(),
                   r.c_str());
    }
    std::fprintf(stderr, "paa optimize: nothing written\n");
    return exit_code(ExitCode::kNegative);
  }

  for (const std::string& w : problem.base.warnings)
    std::fprintf(stderr, "paa optimize: warning: %s\n", w.c_str());
  // Size before work: the stages' evaluations x speeds x one run at the middle of the bounds
  // (the adaptive mode's inner search: ~70 runs per speed) (work_estimate.h).
  {
    OptimizerSettings f, d;
    f.global_evaluations = a.evaluations;
    f.local_evaluations = std::max<long>(1, a.evaluations / 5);
    d.global_evaluations = a.adaptive_evaluations;
    d.local_evaluations = std::max<long>(1, a.adaptive_evaluations / 3);
    const double speeds = static_cast<double>(problem.speeds.size());
    // Robust (issue 12): the nominal round, the ideal relay's and about 6 working cases in one
    // robust round (assumption), 7 optimisations in all; else 1 (+1 for the ideal relay).
    const double rounds = problem.uncertainty.empty() ? 2.0 : 8.0;
    const double runs =
        speeds *
        (static_cast<double>(evaluation_budget(f, ThresholdMode::kFixed)) *
             (rounds + (a.compare_global ? 6 : 0)) +  // the comparison: 6 fixed runs
         70.0 * rounds * static_cast<double>(evaluation_budget(d, ThresholdMode::kAdaptive)));
    DesignPoint middle;
    for (int i = 0; i < kNumDesignVariables; ++i)
      middle[i] = 0.5 * (problem.bounds[i].min + problem.bounds[i].max);
    SimulationOptions probe;
    probe.settings.rtol = problem.rtol;
    const unsigned n_threads = a.threads == 0 ? std::thread::hardware_concurrency() : a.threads;
    check_work("paa optimize", runs,
               time_one_simulation(design_config(problem, middle, problem.speeds.back()), probe),
               static_cast<int>(std::max(1u, n_threads)), a.force);
  }
  // Locked before any work; nothing in the folder changes until the whole report is staged.
  OutputFolder folder(a.out_dir, "optimize");
  const std::string out_dir = folder.staging();

  // What "feasible" means for the objective (max_speed: only the lowest speed must be kept).
  const char* const kept = problem.objective == Objective::kMaxSpeed
                               ? "the lowest speed within every limit"
                               : "every limit kept";
  OptimizerSettings fixed_s;
  fixed_s.global_algorithm = kGlobalAlgorithmNames.parse(a.global, "--global");
  fixed_s.seed = a.seed;
  fixed_s.global_evaluations = a.evaluations;
  fixed_s.local_evaluations = std::max<long>(1, a.evaluations / 5);
  fixed_s.stop = a.cancel;
  // Adaptive evaluations cost ~70x more simulations each (the inner search per speed).
  OptimizerSettings adaptive_s = fixed_s;
  adaptive_s.global_evaluations = a.adaptive_evaluations;
  adaptive_s.local_evaluations = std::max<long>(1, a.adaptive_evaluations / 3);

  auto cancelled = [&a] { return a.cancel && a.cancel->load(); };
  auto progress_for = [&a](const std::string& label, long total) {
    auto bar = std::make_shared<Progress>(label, total);
    return std::make_pair(bar, ProgressCallback([bar, &a, label](const ProgressInfo& p) {
                            bar->advance();
                            if (a.on_progress) a.on_progress(label, p.evaluation, p.budget);
                          }));
  };
  // ---- issue 12: the optimisation, nominal then robust rounds (optim/robust_design.h) ----
  // Every evaluation logged as it goes (evaluations.csv, flushed per line; the folder's staging
  // copy until the end, studies/output_folder.h).
  EvaluationLog evaluation_log((fs::path(out_dir) / "evaluations.csv").string());
  const ModeOptimizer run_mode = [&](const std::string& label, const DesignEvaluator& e,
                                     ThresholdMode mode, const OptimizerSettings& s) {
    auto [bar, cb] = progress_for("optimize " + label, evaluation_budget(s, mode));
    OptimizerSettings logged = s;
    logged.on_evaluation = [&evaluation_log, label](long n, const std::string& stage,
                                                    const DesignPoint& x,
                                                    const DesignEvaluation& ev) {
      evaluation_log.append(label, n, stage, x, ev);
    };
    OptimizationResult r = optimize_design(e, mode, logged, cb);
    bar->finish();
    std::fprintf(stderr, "  %s: objective %.6g (%s), %ld evaluations, %ld simulations, %.1f s\n",
                 label.c_str(), r.evaluation.objective,
                 r.evaluation.feasible ? "feasible" : "infeasible", r.evaluations, r.simulations,
                 r.wall_time);
    return r;
  };
  const RobustOptimization robust =
      optimize_robust(problem, fixed_s, adaptive_s, a.threads, run_mode, a.robust_rounds);
  if (cancelled()) return kOptimizeCancelled;
  problem = robust.problem;
  DesignEvaluator ev(problem, a.threads, IntegratorKind::kFast);
  const OptimizationResult& fixed_r = robust.fixed;
  const OptimizationResult& adaptive_r = robust.adaptive;
  // The global-stage comparison runs on the nominal problem (one case: cheap).
  DesignProblem nominal_problem = problem;
  nominal_problem.cases.clear();
  DesignEvaluator compare_ev(nominal_problem, a.threads, IntegratorKind::kFast);
  // ---- end issue 12 ----
  // The global stage measured: the fixed mode again with the other algorithms, same budgets
  // and seed (why the default is what it is; see optim/nlopt_driver.h).
  json comparison = json::array();
  MarkdownTable comparison_md({"global algorithm", "seed", "objective", "feasible",
                               "best after global", "evaluations", "simulations", "switch-cap hits",
                               "wall [s]"});
  auto add_comparison = [&](const OptimizationResult& r) {
    double after_global = 0.0;
    bool global_feasible = false;
    for (const HistoryEntry& h : r.history) {
      if (h.stage != "global") break;
      after_global = h.best_objective;
      global_feasible = h.best_feasible;
    }
    comparison.push_back({{"global_algorithm", r.global_algorithm},
                          {"seed", r.seed},
                          {"objective", r.evaluation.objective},
                          {"feasible", r.evaluation.feasible},
                          {"best_after_global", after_global},
                          {"best_after_global_feasible", global_feasible},
                          {"evaluations", r.evaluations},
                          {"simulations", r.simulations},
                          {"too_many_switches", r.too_many_switches},
                          {"wall_time", r.wall_time}});
    comparison_md.add_row({r.global_algorithm, std::to_string(r.seed),
                           fx(r.evaluation.objective, 4), r.evaluation.feasible ? "yes" : "no",
                           global_feasible ? fx(after_global, 4) : "infeasible",
                           std::to_string(r.evaluations), std::to_string(r.simulations),
                           std::to_string(r.too_many_switches), fx(r.wall_time, 2)});
  };
  add_comparison(robust.robust ? robust.nominal_fixed : fixed_r);
  if (a.compare_global) {
    // Stochastic algorithms at three seeds (seed, seed + 1, seed + 2); DIRECT-L is
    // deterministic (one run). Six runs of the fixed mode: progress with the time left.
    Progress compare_bar("optimize: global algorithms compared", 6);
    long compared = 0;
    for (GlobalAlgorithm g :
         {GlobalAlgorithm::kDirectL, GlobalAlgorithm::kIsres, GlobalAlgorithm::kCrs2}) {
      const int runs = g == GlobalAlgorithm::kDirectL ? 1 : 3;
      for (int k = 0; k < runs; ++k) {
        OptimizerSettings other = fixed_s;
        other.global_algorithm = g;
        other.seed = a.seed + k;
        if (g == fixed_s.global_algorithm && other.seed == fixed_s.seed) continue;
        std::fprintf(stderr, "  comparing the global stage: fixed mode with %s, seed %lu\n",
                     global_algorithm_name(g), other.seed);
        add_comparison(optimize_design(compare_ev, ThresholdMode::kFixed, other));
        compare_bar.advance();
        if (cancelled()) return kOptimizeCancelled;
        if (a.on_progress) a.on_progress("optimize: global algorithms compared", ++compared, 6);
      }
    }
    compare_bar.finish();
  }

  // 4. The paper's device on the same impacts.
  const Config paper = default_config();
  DesignPoint paper_x = {paper.device.geometry.volume_C0, paper.device.geometry.volume_D0,
                         paper.initial.pressure_C,        paper.device.valve_area,
                         paper.controller.force_ref,      paper.controller.hysteresis};
  DesignProblem paper_problem = problem;
  paper_problem.base = paper;
  paper_problem.base.device.friction = problem.base.device.friction;
  DesignEvaluator paper_ev(paper_problem, a.threads, IntegratorKind::kFast);
  const DesignEvaluation paper_own = paper_ev.evaluate_fixed(paper_x);
  DesignPoint paper_best_x = paper_x;
  const DesignEvaluation paper_fixed = paper_ev.best_shared_force_ref(paper_x, &paper_best_x);
  const DesignEvaluation paper_adaptive = paper_ev.evaluate_adaptive(paper_x);

  // 5. CVODE check of both designs against the true limits.
  DesignEvaluator cvode_ev(problem, a.threads, IntegratorKind::kCvode);
  const DesignEvaluation fixed_cvode = cvode_ev.evaluate_fixed(fixed_r.point);
  const DesignEvaluation adaptive_cvode =
      cvode_ev.evaluate_schedule(adaptive_r.point, adaptive_r.force_refs);

  if (cancelled()) return kOptimizeCancelled;
  // ---- issue 12: robust checks on CVODE (worst cases, samples) and the ideal relay ----
  DesignCheck fixed_check, adaptive_check;
  if (robust.robust) {
    std::fprintf(stderr,
                 "paa optimize: checking on CVODE at the worst cases and on %ld samples "
                 "(seed %lu)\n",
                 a.samples, a.seed);
    fixed_check = check_design(problem, fixed_r.point, fixed_r.force_refs, robust.fixed_worst,
                               a.samples, a.seed, static_cast<int>(a.threads));
    adaptive_check =
        check_design(with_schedule(problem, adaptive_r), adaptive_r.point, adaptive_r.force_refs,
                     robust.adaptive_worst, a.samples, a.seed, static_cast<int>(a.threads));
  }
  // The adaptive schedule at the centre case: what `paa simulate design_adaptive.toml --speeds`
  // reproduces (design_adaptive.toml holds the centre's mass and the schedule).
  const DesignEvaluation adaptive_nominal =
      compare_ev.evaluate_schedule(adaptive_r.point, adaptive_r.force_refs);
  const IdealComparison ideal = a.ideal ? compare_ideal_relay(problem, fixed_r, adaptive_r, fixed_s,
                                                              adaptive_s, a.threads, run_mode)
                                        : IdealComparison{};
  // ---- end issue 12 ----

  // 6. The Ipopt bound at the top speed, for each design's hardware and the paper's device.
  const double v_top = problem.speeds.back();
  json bound_json = json::array();
  std::string bound_md;
  if (a.bound) {
    const double ideal = v_top * v_top / (2.0 * problem.stroke_limit);
    ValveBoundSettings bs;
    bs.intervals = a.bound_intervals;
    bs.stroke_limit = problem.stroke_limit;
    MarkdownTable t({"hardware", "controller", "peak deceleration [g]", "stroke [mm]",
                     "Ipopt status", "iterations", "wall [s]"});
    t.add_row({"any", "ideal rectangular force, v^2/(2 s_lim)", fx(ideal / kStandardGravity, 3),
               fx(problem.stroke_limit * 1e3, 2), "-", "-", "-"});
    auto bound_for = [&](const std::string& name, const DesignProblem& prob, DesignPoint x,
                         double force_ref, const SpeedEvaluation& /*envelope*/) {
      x[kVarForceRef] = force_ref;
      // issue 12: the relay on the same impact as the bound (the centre case), not the
      // envelope over the uncertainty.
      DesignProblem centre = prob;
      centre.cases.clear();
      const SpeedEvaluation relay = DesignEvaluator(centre, 1).evaluate_speed(x, v_top);
      const double tb = now_seconds();
      const ValveBoundResult b = valve_control_bound(design_scenario(prob, x, v_top), bs);
      const double bound_time = now_seconds() - tb;
      bound_json.push_back(
          {{"hardware", name},
           {"speed", v_top},
           {"intervals", bs.intervals},
           {"status", b.status},
           {"solved", b.solved},
           {"peak_deceleration", b.peak_deceleration},
           {"final_time", b.final_time},
           {"final_stroke", b.final_stroke},
           {"iterations", b.iterations},
           {"relay_peak_deceleration", figure_json(relay.figures.peak_deceleration)},
           {"relay_stroke_used", figure_json(relay.figures.stroke_used)},
           {"ideal_peak_deceleration", ideal},
           {"wall_time", bound_time}});
      t.add_row({name, "Ipopt bound: any valve opening u(t) in [0, 1]",
                 b.solved ? fx(b.peak_deceleration / kStandardGravity, 3) : "not solved",
                 b.solved ? fx(b.final_stroke * 1e3, 2) : "-", b.status,
                 std::to_string(b.iterations), fx(bound_time, 2)});
      t.add_row({name, fmt::format("relay as built, F_ref = {:.1f} N", force_ref),
                 fx(relay.figures.peak_deceleration, 1.0 / kStandardGravity, 3),
                 fx(relay.figures.stroke_used, 1e3, 2), "-", "-", "-"});
    };
    bound_for("fixed design", problem, fixed_r.point, fixed_r.force_refs.back(),
              fixed_r.evaluation.speeds.back());
    bound_for("adaptive design", problem, adaptive_r.point, adaptive_r.force_refs.back(),
              adaptive_r.evaluation.speeds.back());
    bound_for("paper device", paper_problem, paper_x, paper_x[kVarForceRef],
              paper_own.speeds.back());
    bound_md = fmt::format(
        "Direct collocation (trapezoidal, {} intervals, free final time) of MODEL.md 2-4 with a "
        "continuous valve opening u(t) in [0, 1] (A_v u(t)), impact of {} kg at {} m/s, the "
        "body stopped (v = 0) within the stroke limit of {} mm, minimising the peak "
        "deceleration (F_gas + F_f)/M; Ipopt with a limited-memory Hessian, started from the "
        "relay's trajectory. No relay on that hardware can do better (up to the collocation "
        "error); nothing can beat the ideal rectangular force.\n\n",
        bs.intervals, problem.mass, v_top, problem.stroke_limit * 1e3);
    bound_md += t.str();
    // The collocation error, estimated: the adaptive hardware's bound at half the intervals.
    DesignPoint xh = adaptive_r.point;
    xh[kVarForceRef] = adaptive_r.force_refs.back();
    ValveBoundSettings half = bs;
    half.intervals = std::max(10, bs.intervals / 2);
    const ValveBoundResult bh = valve_control_bound(design_scenario(problem, xh, v_top), half);
    if (bh.solved) {
      bound_md += fmt::format(
          "\nCollocation error: on the adaptive design's hardware the bound with {} intervals is "
          "{:.3f} g ({}); the difference is the order of the discretisation error of the table "
          "(trapezoidal rule, second order), so a relay within that of its bound is at it.\n",
          half.intervals, bh.peak_deceleration / kStandardGravity, bh.status);
    }
    bound_json.push_back({{"hardware", "adaptive design, half the intervals"},
                          {"intervals", half.intervals},
                          {"status", bh.status},
                          {"solved", bh.solved},
                          {"peak_deceleration", bh.peak_deceleration}});
  }

  // Outputs.
  make_directories((fs::path(out_dir) / "curves").string());
  const bool any_feasible = fixed_r.evaluation.feasible || adaptive_r.evaluation.feasible;
  if (fixed_r.evaluation.feasible) {
    Config c = design_config(problem, fixed_r.point, v_top);
    c.note =
        fmt::format("paa optimize fixed-threshold design of {} (seed {})", problem.source, a.seed);
    write_file_atomic((fs::path(out_dir) / "design.toml").string(), to_toml(c));
  }
  if (adaptive_r.evaluation.feasible) {
    DesignPoint x = adaptive_r.point;
    x[kVarForceRef] = adaptive_r.force_refs.back();
    Config c = design_config(problem, x, v_top);
    c.note = schedule_note(adaptive_r);
    // issue 12: the schedule as the controller uses it ([controller.force_ref_schedule]).
    c.controller.schedule_speed = problem.speeds;
    c.controller.schedule_force_ref = adaptive_r.force_refs;
    write_file_atomic((fs::path(out_dir) / "design_adaptive.toml").string(), to_toml(c));
  }

  // Force-stroke curves, per speed.
  for (size_t i = 0; i < problem.speeds.size(); ++i) {
    const double v = problem.speeds[i];
    write_curve(problem, fixed_r.point, fixed_r.force_refs[i], v,
                (fs::path(out_dir) / "curves" / fmt::format("fixed_{}.csv", i)).string());
    write_curve(problem, adaptive_r.point, adaptive_r.force_refs[i], v,
                (fs::path(out_dir) / "curves" / fmt::format("adaptive_{}.csv", i)).string());
  }
  // Figures against speed.
  CsvTable sp({"speed", "fixed_absorbed", "adaptive_absorbed", "paper_absorbed",
               "fixed_deceleration_g", "adaptive_deceleration_g", "paper_deceleration_g",
               "ideal_deceleration_g", "limit_deceleration_g", "fixed_stroke_mm",
               "adaptive_stroke_mm", "paper_stroke_mm", "limit_stroke_mm", "fixed_efficiency",
               "adaptive_efficiency", "fixed_force_ref", "adaptive_force_ref"});
  for (size_t i = 0; i < problem.speeds.size(); ++i) {
    const double v = problem.speeds[i];
    const ImpactFigures& f = fixed_r.evaluation.speeds[i].figures;
    const ImpactFigures& d = adaptive_r.evaluation.speeds[i].figures;
    const ImpactFigures& q = paper_own.speeds[i].figures;
    const double g = 1.0 / kStandardGravity;
    sp.add_row({format_number(v), figure_cell(f.absorbed_fraction),
                figure_cell(d.absorbed_fraction), figure_cell(q.absorbed_fraction),
                figure_cell(f.peak_deceleration, g), figure_cell(d.peak_deceleration, g),
                figure_cell(q.peak_deceleration, g),
                format_number(v * v / (2 * problem.stroke_limit) / kStandardGravity),
                format_number(problem.deceleration_limit / kStandardGravity),
                figure_cell(f.stroke_used, 1e3), figure_cell(d.stroke_used, 1e3),
                figure_cell(q.stroke_used, 1e3), format_number(problem.stroke_limit * 1e3),
                figure_cell(f.force_stroke_efficiency), figure_cell(d.force_stroke_efficiency),
                format_number(fixed_r.force_refs[i]), format_number(adaptive_r.force_refs[i])});
  }
  write_file_atomic((fs::path(out_dir) / "speeds.csv").string(), sp.str());
  write_file_atomic((fs::path(out_dir) / "history_fixed.csv").string(), history_csv(fixed_r));
  write_file_atomic((fs::path(out_dir) / "history_adaptive.csv").string(), history_csv(adaptive_r));

  std::vector<std::string> plot_errors;
  if (a.plots) {
    std::string err;
    auto plot = [&](const std::string& name, const std::string& title, const std::string& xl,
                    const std::string& yl, const std::vector<Curve>& curves) {
      if (!plot_lines(out_dir, name, title, xl, yl, curves, &err)) plot_errors.push_back(err);
    };
    for (const char* mode : {"fixed", "adaptive"}) {
      std::vector<Curve> curves;
      for (size_t i = 0; i < problem.speeds.size(); ++i) {
        curves.push_back({fmt::format("curves/{}_{}.csv", mode, i), "z", "F_e",
                          fmt::format("{} m/s", problem.speeds[i]), 1e3, 1.0, "lines"});
      }
      plot(fmt::format("force_stroke_{}", mode),
           fmt::format("Force-stroke curves, {} threshold (M = {} kg)", mode, problem.mass),
           "stroke z [mm]", "force F_e [N]", curves);
    }
    plot("absorbed_vs_speed", "Absorbed fraction against impact speed", "impact speed [m/s]",
         "absorbed fraction [-]",
         {{"speeds.csv", "speed", "fixed_absorbed", "fixed threshold", 1, 1, "linespoints"},
          {"speeds.csv", "speed", "adaptive_absorbed", "adaptive threshold", 1, 1, "linespoints"},
          {"speeds.csv", "speed", "paper_absorbed", "paper device, 600 N", 1, 1, "linespoints"}});
    plot("deceleration_vs_speed", "Peak deceleration against impact speed", "impact speed [m/s]",
         "peak deceleration [g]",
         {{"speeds.csv", "speed", "fixed_deceleration_g", "fixed threshold", 1, 1, "linespoints"},
          {"speeds.csv", "speed", "adaptive_deceleration_g", "adaptive threshold", 1, 1,
           "linespoints"},
          {"speeds.csv", "speed", "paper_deceleration_g", "paper device, 600 N", 1, 1,
           "linespoints"},
          {"speeds.csv", "speed", "ideal_deceleration_g", "ideal v^2/(2 s_lim)", 1, 1, "lines"},
          {"speeds.csv", "speed", "limit_deceleration_g", "limit", 1, 1, "lines"}});
    plot("stroke_vs_speed", "Stroke used against impact speed", "impact speed [m/s]",
         "stroke used [mm]",
         {{"speeds.csv", "speed", "fixed_stroke_mm", "fixed threshold", 1, 1, "linespoints"},
          {"speeds.csv", "speed", "adaptive_stroke_mm", "adaptive threshold", 1, 1, "linespoints"},
          {"speeds.csv", "speed", "paper_stroke_mm", "paper device, 600 N", 1, 1, "linespoints"},
          {"speeds.csv", "speed", "limit_stroke_mm", "limit", 1, 1, "lines"}});
    plot("schedule", "Force threshold against impact speed", "impact speed [m/s]", "force_ref [N]",
         {{"speeds.csv", "speed", "adaptive_force_ref", "adaptive schedule", 1, 1, "linespoints"},
          {"speeds.csv", "speed", "fixed_force_ref", "fixed threshold", 1, 1, "lines"}});
    plot(
        "history",
        "Optimiser history (merit = objective - 10 violation, clipped at -1; best: feasible)",
        "evaluation", "objective [-]",
        {{"history_fixed.csv", "evaluation", "merit", "fixed: each evaluation", 1, 1, "points"},
         {"history_fixed.csv", "evaluation", "best", "fixed: best feasible", 1, 1, "lines"},
         {"history_adaptive.csv", "evaluation", "merit", "adaptive: each evaluation", 1, 1,
          "points"},
         {"history_adaptive.csv", "evaluation", "best", "adaptive: best feasible", 1, 1, "lines"}});
    for (const std::string& e : plot_errors)
      std::fprintf(stderr, "paa optimize: plot: %s\n", e.c_str());
  }

  const long simulations = robust.simulations + compare_ev.counters().simulations +
                           ev.counters().simulations + paper_ev.counters().simulations +
                           cvode_ev.counters().simulations + ideal.simulations +
                           fixed_check.cvode_worst.runs + fixed_check.samples.runs +
                           adaptive_check.cvode_worst.runs + adaptive_check.samples.runs;
  const long capped = fixed_r.too_many_switches + adaptive_r.too_many_switches +
                      compare_ev.counters().too_many_switches + ev.counters().too_many_switches +
                      paper_ev.counters().too_many_switches;
  const double wall = now_seconds() - t_start;
  // [us] mean wall time inside simulate() of a fast-path impact (threads counted separately;
  // inflated when other processes share the cores).
  const double mean_sim_us =
      static_cast<double>(ev.counters().microseconds + paper_ev.counters().microseconds +
                          compare_ev.counters().microseconds) /
      std::max<long>(1, ev.counters().simulations + paper_ev.counters().simulations +
                            compare_ev.counters().simulations);

  // report.json
  auto mode_json = [&](const OptimizationResult& r, const DesignEvaluation& cv) {
    return json{{"design", point_json(r.point, r.mode == ThresholdMode::kFixed)},
                {"force_refs", r.force_refs},
                {"evaluation", evaluation_json(r.evaluation)},
                {"cvode_check", evaluation_json(cv)},
                {"cvode_all_limits_kept", cv.feasible},
                {"evaluations", r.evaluations},
                {"simulations", r.simulations},
                {"too_many_switches", r.too_many_switches},
                {"failures", r.failures},
                {"wall_time", r.wall_time},
                {"global_algorithm", r.global_algorithm},
                {"global_code", r.global_code},
                {"local_code", r.local_code}};
  };
  json bounds = json::object();
  for (int i = 0; i < kNumDesignVariables; ++i) {
    bounds[design_variable_name(i)] = {problem.bounds[i].min, problem.bounds[i].max};
  }
  json report = {
      {"units", "SI: m, m^2, m^3, kg, s, N, Pa (absolute), m/s^2; margins (limit - value)/limit"},
      {"problem",
       {{"source", problem.source},
        {"mass", problem.mass},
        {"speeds", problem.speeds},
        {"stroke_limit", problem.stroke_limit},
        {"deceleration_limit", problem.deceleration_limit},
        {"pressure_limit", problem.pressure_limit},
        {"objective", objective_name(problem.objective)},
        {"max_valve_switches", problem.max_valve_switches},
        {"rtol", problem.rtol},
        {"safety_margin", problem.safety_margin},
        {"bounds", bounds}}},
      {"seed", a.seed},
      {"evaluations_flag", a.evaluations},
      {"fixed", mode_json(fixed_r, fixed_cvode)},
      {"adaptive", mode_json(adaptive_r, adaptive_cvode)},
      {"paper_device",
       {{"design", point_json(paper_x, true)},
        {"own_threshold", evaluation_json(paper_own)},
        {"best_fixed_threshold", paper_best_x[kVarForceRef]},
        {"best_fixed", evaluation_json(paper_fixed)},
        {"adaptive", evaluation_json(paper_adaptive)}}},
      {"ipopt_bound", bound_json},
      {"robust", robust_report_json(problem, robust, fixed_check, adaptive_check)},  // issue 12
      {"ideal_relay", ideal_report_json(ideal)},
      {"adaptive_schedule_nominal", evaluation_json(adaptive_nominal)},  // issue 12 // issue 12
      {"global_comparison", comparison},
      {"simulations", simulations},
      {"too_many_switches", capped},
      {"mean_fast_simulation_time", mean_sim_us * 1e-6},
      {"wall_time", wall},
      {"threads", a.threads == 0 ? std::thread::hardware_concurrency() : a.threads},
      {"warnings", problem.base.warnings}};
  write_file_atomic((fs::path(out_dir) / "report.json").string(), json_text(report));

  // report.md
  std::ostringstream md;
  md << "# Design optimisation: `paa optimize`\n\n";
  md << fmt::format(
      "Problem: {}. Body mass {} kg; impact speeds {} m/s ({} points); limits: stroke {} mm, "
      "peak deceleration {:.4g} m/s^2 ({:.3g} g), peak chamber pressure {} MPa (absolute). "
      "Objective: {} (larger is better). Fast path (DOPRI5) at rtol {}, a safety margin of "
      "{} (relative) kept on every limit; a relay switching more than {} times in one impact "
      "counts as infeasible.\n\n",
      problem.source, problem.mass, fmt::join(problem.speeds, ", "), problem.speeds.size(),
      problem.stroke_limit * 1e3, problem.deceleration_limit,
      problem.deceleration_limit / kStandardGravity, problem.pressure_limit * 1e-6,
      objective_name(problem.objective), problem.rtol, problem.safety_margin,
      problem.max_valve_switches);
  md << fmt::format(
      "Optimiser: NLopt {} global stage ({} evaluations fixed, {} adaptive) on the penalised "
      "objective, LN_COBYLA polish ({} / {} evaluations) with one inequality per speed and "
      "limit; fixed mode: from each of the {} best distinct global points a 1-D force_ref scan ({} "
      "evaluations) then COBYLA, and a last scan of the best. Adaptive mode: force_ref "
      "chosen per speed by an inner 1-D search (scan + 2 refinement rounds + golden section). "
      "Seed {}.\n\n",
      fixed_r.global_algorithm, fixed_s.global_evaluations, adaptive_s.global_evaluations,
      fixed_s.local_evaluations, adaptive_s.local_evaluations, fixed_s.starts,
      fixed_s.scan_evaluations, a.seed);
  {
    // The spread of each algorithm over its runs in the comparison (measured, below).
    std::string spread;
    for (const char* name : {"GN_DIRECT_L", "GN_ISRES", "GN_CRS2_LM"}) {
      double lo = 1e300, hi = -1e300;
      int runs = 0, feasible = 0;
      for (const json& c : comparison) {
        if (c["global_algorithm"] != name) continue;
        ++runs;
        if (!c["feasible"].get<bool>()) continue;
        ++feasible;
        lo = std::min(lo, c["objective"].get<double>());
        hi = std::max(hi, c["objective"].get<double>());
      }
      if (runs == 0) continue;
      spread += fmt::format("{}{}: {} of {} runs feasible", spread.empty() ? "" : "; ", name,
                            feasible, runs);
      if (feasible > 0) spread += fmt::format(", objective {:.4f} to {:.4f}", lo, hi);
    }
    md << "The global stage is chosen by measurement: the table below runs the fixed mode with "
          "each NLopt global algorithm at the same budgets (the stochastic ones at three seeds). "
       << spread << ".\n\n";
  }
  md << "### The global stage, measured (fixed mode, same budgets)\n\n"
     << comparison_md.str()
     << "\n\"best after global\": the best design of the global stage alone, before COBYLA and "
        "the force_ref scan.\n\n";
  md << "## The designs and their bounds\n\n"
     << design_table(problem, fixed_r, adaptive_r) << "\n"
     << active_bounds_md(problem, fixed_r, adaptive_r);  // issue 12
  md << fmt::format(
      "Objective ({}): fixed threshold {:.4f} ({}), adaptive threshold {:.4f} ({}); "
      "paper device with its 600 N: {:.4f} ({}).\n\n",
      objective_name(problem.objective), fixed_r.evaluation.objective,
      fixed_r.evaluation.feasible ? kept : "INFEASIBLE", adaptive_r.evaluation.objective,
      adaptive_r.evaluation.feasible ? kept : "INFEASIBLE", paper_own.objective,
      paper_own.feasible ? kept : "limits broken");
  md << "## Fixed threshold (one force_ref for every impact)\n\n"
     << speed_table(fixed_r.evaluation) << "\n";
  md << "## Adaptive threshold (force_ref(v) chosen per impact speed, hardware shared)\n\n"
     << speed_table(adaptive_r.evaluation) << "\n";
  {
    MarkdownTable t({"v [m/s]", "absorbed, fixed", "absorbed, adaptive", "gain", "a_peak fixed [g]",
                     "a_peak adaptive [g]", "ideal v^2/(2 s_lim) [g]"});
    for (size_t i = 0; i < problem.speeds.size(); ++i) {
      const double v = problem.speeds[i];
      const std::optional<double> af = fixed_r.evaluation.speeds[i].figures.absorbed_fraction;
      const std::optional<double> aa = adaptive_r.evaluation.speeds[i].figures.absorbed_fraction;
      const std::optional<double> gain = af && aa ? std::optional<double>(*aa - *af) : std::nullopt;
      t.add_row(
          {fx(v, 2), fx(af, 1.0, 4), fx(aa, 1.0, 4), fx(gain, 1.0, 4),
           fx(fixed_r.evaluation.speeds[i].figures.peak_deceleration, 1.0 / kStandardGravity, 3),
           fx(adaptive_r.evaluation.speeds[i].figures.peak_deceleration, 1.0 / kStandardGravity, 3),
           fx(v * v / (2 * problem.stroke_limit) / kStandardGravity, 3)});
    }
    md << "## Fixed against adaptive: what adaptivity buys\n\n" << t.str() << "\n";
  }
  md << fmt::format(
      "## The paper's device on the same impacts\n\nMODEL.md table device (V_C0 = {} m^3, "
      "V_D0 = {} m^3, p_init = {} MPa, A_v = {} mm^2, dF = {} N).\n\nWith its F_ref = {} N:\n\n",
      paper_x[kVarVolumeC0], paper_x[kVarVolumeD0], paper_x[kVarInitialPressure] * 1e-6,
      paper_x[kVarValveArea] * 1e6, paper_x[kVarHysteresis], paper_x[kVarForceRef]);
  md << speed_table(paper_own) << "\n";
  md << fmt::format("With the best fixed threshold for it ({:.1f} N, objective {:.4f}, {}):\n\n",
                    paper_best_x[kVarForceRef], paper_fixed.objective,
                    paper_fixed.feasible ? kept : "limits broken")
     << speed_table(paper_fixed) << "\n";
  md << fmt::format("Adaptively (objective {:.4f}, {}):\n\n", paper_adaptive.objective,
                    paper_adaptive.feasible ? kept : "limits broken")
     << speed_table(paper_adaptive) << "\n";
  // issue 12: robust design and the controller as built (studies/optimize_report_robust.h).
  md << robust_report_md(problem, robust, fixed_check, adaptive_check)
     << ideal_report_md(problem, fixed_r, adaptive_r, ideal);
  md << fmt::format(
            "## The adaptive schedule as the controller uses it\n\ndesign_adaptive.toml holds it "
            "as [controller.force_ref_schedule] (measured impact speed = F_ref, linear between, "
            "clamped); `paa simulate design_adaptive.toml --speeds {}:{}:{} --rtol {}` runs it at "
            "the sampled speeds for the centre case ({} kg, nominal device):\n\n",
            problem.speeds.front(), problem.speeds.back(), problem.speeds.size(), problem.rtol,
            problem.mass)
     << speed_table(adaptive_nominal) << "\n";
  md << "## CVODE check (rtol 1e-9, no safety margin)\n\n";
  md << fmt::format("Fixed design: {}.\n\n", fixed_cvode.feasible
                                                 ? "every limit kept at every speed"
                                                 : "LIMITS BROKEN (see table)")
     << speed_table(fixed_cvode) << "\n";
  md << fmt::format("Adaptive design: {}.\n\n", adaptive_cvode.feasible
                                                    ? "every limit kept at every speed"
                                                    : "LIMITS BROKEN (see table)")
     << speed_table(adaptive_cvode) << "\n";
  if (a.bound)
    md << "## The Ipopt bound: what any valve controller could do\n\n" << bound_md << "\n\n";
  md << "## Cost\n\n";
  md << fmt::format(
      "{} simulations in all ({} fixed, {} adaptive, the rest the global-stage comparison, the "
      "paper's device, the curves and the CVODE check); {} hit the switch cap of {} ({:.3f} % of "
      "the fast-path runs); {} threads; wall "
      "time {:.1f} s (fixed {:.1f} s, adaptive {:.1f} s); mean time inside simulate() per "
      "fast-path impact {:.1f} us (per thread, with whatever else shared the cores).\n\n",
      simulations, fixed_r.simulations, adaptive_r.simulations, capped, problem.max_valve_switches,
      100.0 * capped /
          std::max<long>(1, ev.counters().simulations + paper_ev.counters().simulations +
                                compare_ev.counters().simulations),
      a.threads == 0 ? std::thread::hardware_concurrency() : a.threads, wall, fixed_r.wall_time,
      adaptive_r.wall_time, mean_sim_us);
  md << "Files: design.toml (fixed design, `paa simulate` runs it at the top speed), "
        "design_adaptive.toml (with its [controller.force_ref_schedule]), report.json, speeds.csv, "
        "history_*.csv, evaluations.csv (every evaluation, its design and responses), "
        "curves/*.csv; plots "
        "force_stroke_fixed.png, force_stroke_adaptive.png, absorbed_vs_speed.png, "
        "deceleration_vs_speed.png, stroke_vs_speed.png, schedule.png, history.png.\n";
  if (!plot_errors.empty()) md << "\nPlots not made: " << plot_errors.size() << " (gnuplot).\n";
  if (!problem.base.warnings.empty()) {
    md << "\nWarnings (implausible values of the problem file):\n\n";
    for (const std::string& w : problem.base.warnings) md << "- " << w << "\n";
  }
  write_file_atomic((fs::path(out_dir) / "report.md").string(), md.str());
  folder.commit();

  std::fprintf(stderr, "paa optimize: wrote %s (%ld simulations, %.1f s)\n", a.out_dir.c_str(),
               simulations, wall);
  if (!any_feasible) {
    std::fprintf(stderr, "paa optimize: no design kept every limit: no design.toml written\n");
    return exit_code(ExitCode::kNegative);
  }
  return exit_code(ExitCode::kDone);
}

void register_optimize(CLI::App& app) {
  auto args = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "optimize",
      "design optimisation over an impact-speed range: fixed and adaptive force thresholds "
      "(NLopt), CVODE check, Ipopt bound; exit code 3 for an infeasible problem or no feasible "
      "design");
  cmd->add_option("problem", args->problem_path,
                  "problem file (TOML: [problem], [design] and device tables); default: built-in");
  cmd->add_option("--out", args->out_dir, "output folder")->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the stochastic stages (printed)")
      ->check(seed_check())
      ->capture_default_str();
  cmd->add_option("--evaluations", args->evaluations,
                  "global-stage design evaluations of the fixed mode (COBYLA: N/5)")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  cmd->add_option("--adaptive-evaluations", args->adaptive_evaluations,
                  "global-stage design evaluations of the adaptive mode (COBYLA: N/3); each runs "
                  "the inner force_ref search at every speed (~70 simulations per speed)")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  cmd->add_option("--global", args->global, "NLopt global algorithm")
      ->check(CLI::IsMember(kGlobalAlgorithmNames.names()))
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (default: all cores)")
      ->check(threads_check());
  cmd->add_flag("--force", args->force, "start a job estimated to run longer than 30 min");
  cmd->add_option("--bound-intervals", args->bound_intervals,
                  "collocation intervals of the Ipopt bound")
      ->check(CLI::Range(10, 2000))
      ->capture_default_str();
  cmd->add_option("--write-problem", args->write_problem,
                  "write the problem (default: the built-in one) as TOML to this file and stop");
  cmd->add_flag("--no-compare-global{false}", args->compare_global,
                "skip the measured comparison of the global algorithms (fixed mode)");
  cmd->add_flag("--no-bound{false}", args->bound, "skip the Ipopt bound");
  cmd->add_option("--samples", args->samples,
                  "robust design: fresh seeded samples of the uncertain parameters each design "
                  "is checked on (CVODE); 0 skips")
      ->check(CLI::Range(0L, 100000L))
      ->capture_default_str();
  cmd->add_option("--robust-rounds", args->robust_rounds,
                  "robust design: most rounds of optimisation on a growing set of worst cases")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  cmd->add_flag("--no-ideal{false}", args->ideal,
                "skip the ideal relay's optimum (what the ideal relay promises)");
  cmd->add_flag("--no-plots{false}", args->plots, "skip the PNG plots");
  cmd->callback([args]() {
    // Exit code 3: infeasible problem, 4: no feasible design (after every file was written).
    command_exit_code() = run_optimize(*args);
  });
}

}  // namespace paa
