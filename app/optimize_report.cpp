// optimize_report.cpp: the files of `paa optimize` from its result (app/optimize_report.h).
#include "app/optimize_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "app/optimize_report_robust.h"
#include "core/check.h"
#include "core/config.h"
#include "studies/io.h"
#include "studies/plots.h"
#include "studies/summary.h"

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

std::string schedule_note(const OptimizationResult& r) {
  std::string s = "adaptive force_ref schedule [m/s -> N]:";
  for (const SpeedEvaluation& e : r.evaluation.speeds) {
    s += fmt::format(" {:.4g}->{:.6g}", e.speed, e.force_ref);
  }
  return s;
}

json mode_json(const OptimizationResult& r, const DesignEvaluation& cv) {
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
}

json comparison_json(const std::vector<GlobalComparisonRun>& runs) {
  json out = json::array();
  for (const GlobalComparisonRun& c : runs) {
    out.push_back({{"global_algorithm", c.global_algorithm},
                   {"seed", c.seed},
                   {"objective", c.objective},
                   {"feasible", c.feasible},
                   {"best_after_global", c.best_after_global},
                   {"best_after_global_feasible", c.best_after_global_feasible},
                   {"evaluations", c.evaluations},
                   {"simulations", c.simulations},
                   {"too_many_switches", c.too_many_switches},
                   {"wall_time", c.wall_time}});
  }
  return out;
}

// The ideal rectangular force's peak deceleration at the top speed, v^2 / (2 s_lim).
double ideal_deceleration(const DesignProblem& problem) {
  const double v_top = problem.speeds.back();
  return v_top * v_top / (2.0 * problem.stroke_limit);
}

json bounds_json(const OptimizeResult& res) {
  json out = json::array();
  if (!res.spec.bound) return out;
  const DesignProblem& problem = res.problem();
  for (const BoundRun& r : res.bounds) {
    const ValveBoundResult& b = r.bound;
    out.push_back({{"hardware", r.hardware},
                   {"speed", problem.speeds.back()},
                   {"intervals", res.spec.bound_intervals},
                   {"status", b.status},
                   {"solved", b.solved},
                   {"peak_deceleration", b.peak_deceleration},
                   {"final_time", b.final_time},
                   {"final_stroke", b.final_stroke},
                   {"iterations", b.iterations},
                   {"relay_peak_deceleration", figure_json(r.relay.figures.peak_deceleration)},
                   {"relay_stroke_used", figure_json(r.relay.figures.stroke_used)},
                   {"ideal_peak_deceleration", ideal_deceleration(problem)},
                   {"wall_time", r.wall_time}});
  }
  out.push_back({{"hardware", "adaptive design, half the intervals"},
                 {"intervals", res.half_intervals},
                 {"status", res.half_bound.status},
                 {"solved", res.half_bound.solved},
                 {"peak_deceleration", res.half_bound.peak_deceleration}});
  return out;
}

json problem_json(const DesignProblem& problem) {
  json bounds = json::object();
  for (int i = 0; i < kNumDesignVariables; ++i) {
    bounds[design_variable_name(i)] = {problem.bounds[i].min, problem.bounds[i].max};
  }
  return {{"source", problem.source},
          {"mass", problem.mass},
          {"speeds", problem.speeds},
          {"stroke_limit", problem.stroke_limit},
          {"deceleration_limit", problem.deceleration_limit},
          {"pressure_limit", problem.pressure_limit},
          {"objective", objective_name(problem.objective)},
          {"max_valve_switches", problem.max_valve_switches},
          {"rtol", problem.rtol},
          {"safety_margin", problem.safety_margin},
          {"bounds", bounds},
          {"effects", effects_json(problem.base.effects)}};
}

// What "feasible" means for the objective (max_speed: only the lowest speed must be kept).
const char* kept_text(const DesignProblem& problem) {
  return problem.objective == Objective::kMaxSpeed ? "the lowest speed within every limit"
                                                   : "every limit kept";
}

// The spread of each algorithm over its runs in the comparison.
std::string comparison_spread(const std::vector<GlobalComparisonRun>& comparison) {
  std::string spread;
  for (const char* name : {"GN_DIRECT_L", "GN_ISRES", "GN_CRS2_LM"}) {
    double lo = 1e300, hi = -1e300;
    int runs = 0, feasible = 0;
    for (const GlobalComparisonRun& c : comparison) {
      if (c.global_algorithm != name) continue;
      ++runs;
      if (!c.feasible) continue;
      ++feasible;
      lo = std::min(lo, c.objective);
      hi = std::max(hi, c.objective);
    }
    if (runs == 0) continue;
    spread += fmt::format("{}{}: {} of {} runs feasible", spread.empty() ? "" : "; ", name,
                          feasible, runs);
    if (feasible > 0) spread += fmt::format(", objective {:.4f} to {:.4f}", lo, hi);
  }
  return spread;
}

std::string comparison_table(const std::vector<GlobalComparisonRun>& comparison) {
  MarkdownTable t({"global algorithm", "seed", "objective", "feasible", "best after global",
                   "evaluations", "simulations", "switch-cap hits", "wall [s]"});
  for (const GlobalComparisonRun& c : comparison) {
    t.add_row({c.global_algorithm, std::to_string(c.seed), fx(c.objective, 4),
               c.feasible ? "yes" : "no",
               c.best_after_global_feasible ? fx(c.best_after_global, 4) : "infeasible",
               std::to_string(c.evaluations), std::to_string(c.simulations),
               std::to_string(c.too_many_switches), fx(c.wall_time, 2)});
  }
  return t.str();
}

// The problem, the optimiser and the measured comparison of the global stage.
std::string md_problem_and_optimiser(const OptimizeResult& res) {
  const DesignProblem& problem = res.problem();
  const OptimizerSettings& fixed_s = res.fixed_settings;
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
  // Issue 12 item 5: which model the design was made on (a calibrated.toml of paa diagnose as
  // the problem's device tables brings its named effects).
  md << fmt::format("Device model designed on: the device tables of {}; effects: {}.\n\n",
                    problem.source, effects_text(problem.base.effects));
  md << fmt::format(
      "Optimiser: NLopt {} global stage ({} evaluations fixed, {} adaptive) on the penalised "
      "objective, LN_COBYLA polish ({} / {} evaluations) with one inequality per speed and "
      "limit; fixed mode: from each of the {} best distinct global points a 1-D force_ref scan ({} "
      "evaluations) then COBYLA, and a last scan of the best. Adaptive mode: force_ref "
      "chosen per speed by an inner 1-D search (scan + 2 refinement rounds + golden section). "
      "Seed {}.\n\n",
      res.robust.fixed.global_algorithm, fixed_s.global_evaluations,
      res.adaptive_settings.global_evaluations, fixed_s.local_evaluations,
      res.adaptive_settings.local_evaluations, fixed_s.starts, fixed_s.scan_evaluations,
      res.spec.seed);
  md << "The global stage is chosen by measurement: the table below runs the fixed mode with "
        "each NLopt global algorithm at the same budgets (the stochastic ones at three seeds). "
     << comparison_spread(res.comparison) << ".\n\n";
  md << "### The global stage, measured (fixed mode, same budgets)\n\n"
     << comparison_table(res.comparison)
     << "\n\"best after global\": the best design of the global stage alone, before COBYLA and "
        "the force_ref scan.\n\n";
  return md.str();
}

// Fixed against adaptive, per speed: what adaptivity buys.
std::string adaptivity_table(const OptimizeResult& res) {
  const DesignProblem& problem = res.problem();
  const DesignEvaluation& fe = res.robust.fixed.evaluation;
  const DesignEvaluation& ae = res.robust.adaptive.evaluation;
  MarkdownTable t({"v [m/s]", "absorbed, fixed", "absorbed, adaptive", "gain", "a_peak fixed [g]",
                   "a_peak adaptive [g]", "ideal v^2/(2 s_lim) [g]"});
  for (size_t i = 0; i < problem.speeds.size(); ++i) {
    const double v = problem.speeds[i];
    const std::optional<double> af = fe.speeds[i].figures.absorbed_fraction;
    const std::optional<double> aa = ae.speeds[i].figures.absorbed_fraction;
    const std::optional<double> gain = af && aa ? std::optional<double>(*aa - *af) : std::nullopt;
    t.add_row({fx(v, 2), fx(af, 1.0, 4), fx(aa, 1.0, 4), fx(gain, 1.0, 4),
               fx(fe.speeds[i].figures.peak_deceleration, 1.0 / kStandardGravity, 3),
               fx(ae.speeds[i].figures.peak_deceleration, 1.0 / kStandardGravity, 3),
               fx(v * v / (2 * problem.stroke_limit) / kStandardGravity, 3)});
  }
  return t.str();
}

// The designs, their bounds and their per-speed figures.
std::string md_designs(const OptimizeResult& res) {
  const DesignProblem& problem = res.problem();
  const OptimizationResult& fixed_r = res.robust.fixed;
  const OptimizationResult& adaptive_r = res.robust.adaptive;
  const char* const kept = kept_text(problem);
  std::ostringstream md;
  md << "## The designs and their bounds\n\n"
     << design_table(problem, fixed_r, adaptive_r) << "\n"
     << active_bounds_md(problem, fixed_r, adaptive_r);  // issue 12
  md << fmt::format(
      "Objective ({}): fixed threshold {:.4f} ({}), adaptive threshold {:.4f} ({}); "
      "paper device with its 600 N: {:.4f} ({}).\n\n",
      objective_name(problem.objective), fixed_r.evaluation.objective,
      fixed_r.evaluation.feasible ? kept : "INFEASIBLE", adaptive_r.evaluation.objective,
      adaptive_r.evaluation.feasible ? kept : "INFEASIBLE", res.paper_own.objective,
      res.paper_own.feasible ? kept : "limits broken");
  md << "## Fixed threshold (one force_ref for every impact)\n\n"
     << speed_table(fixed_r.evaluation) << "\n";
  md << "## Adaptive threshold (force_ref(v) chosen per impact speed, hardware shared)\n\n"
     << speed_table(adaptive_r.evaluation) << "\n";
  md << "## Fixed against adaptive: what adaptivity buys\n\n" << adaptivity_table(res) << "\n";
  return md.str();
}

std::string md_paper_device(const OptimizeResult& res) {
  const char* const kept = kept_text(res.problem());
  const DesignPoint& x = res.paper_point;
  std::ostringstream md;
  md << fmt::format(
      "## The paper's device on the same impacts\n\nMODEL.md table device (V_C0 = {} m^3, "
      "V_D0 = {} m^3, p_init = {} MPa, A_v = {} mm^2, dF = {} N).\n\nWith its F_ref = {} N:\n\n",
      x[kVarVolumeC0], x[kVarVolumeD0], x[kVarInitialPressure] * 1e-6, x[kVarValveArea] * 1e6,
      x[kVarHysteresis], x[kVarForceRef]);
  md << speed_table(res.paper_own) << "\n";
  md << fmt::format("With the best fixed threshold for it ({:.1f} N, objective {:.4f}, {}):\n\n",
                    res.paper_best_point[kVarForceRef], res.paper_fixed.objective,
                    res.paper_fixed.feasible ? kept : "limits broken")
     << speed_table(res.paper_fixed) << "\n";
  md << fmt::format("Adaptively (objective {:.4f}, {}):\n\n", res.paper_adaptive.objective,
                    res.paper_adaptive.feasible ? kept : "limits broken")
     << speed_table(res.paper_adaptive) << "\n";
  return md.str();
}

// Robust design, the controller as built, the schedule at the centre and the CVODE check.
std::string md_checks(const OptimizeResult& res) {
  const DesignProblem& problem = res.problem();
  std::ostringstream md;
  // issue 12: robust design and the controller as built (app/optimize_report_robust.h).
  md << robust_report_md(problem, res.robust, res.fixed_check, res.adaptive_check)
     << ideal_report_md(problem, res.robust.fixed, res.robust.adaptive, res.ideal);
  md << fmt::format(
            "## The adaptive schedule as the controller uses it\n\ndesign_adaptive.toml holds it "
            "as [controller.force_ref_schedule] (measured impact speed = F_ref, linear between, "
            "clamped); `paa simulate design_adaptive.toml --speeds {}:{}:{} --rtol {}` runs it at "
            "the sampled speeds for the centre case ({} kg, nominal device):\n\n",
            problem.speeds.front(), problem.speeds.back(), problem.speeds.size(), problem.rtol,
            problem.mass)
     << speed_table(res.adaptive_nominal) << "\n";
  md << "## CVODE check (rtol 1e-9, no safety margin)\n\n";
  md << fmt::format("Fixed design: {}.\n\n", res.fixed_cvode.feasible
                                                 ? "every limit kept at every speed"
                                                 : "LIMITS BROKEN (see table)")
     << speed_table(res.fixed_cvode) << "\n";
  md << fmt::format("Adaptive design: {}.\n\n", res.adaptive_cvode.feasible
                                                    ? "every limit kept at every speed"
                                                    : "LIMITS BROKEN (see table)")
     << speed_table(res.adaptive_cvode) << "\n";
  return md.str();
}

// The Ipopt bound's section body (spec.bound only).
std::string md_bound(const OptimizeResult& res) {
  const DesignProblem& problem = res.problem();
  const double v_top = problem.speeds.back();
  MarkdownTable t({"hardware", "controller", "peak deceleration [g]", "stroke [mm]", "Ipopt status",
                   "iterations", "wall [s]"});
  t.add_row({"any", "ideal rectangular force, v^2/(2 s_lim)",
             fx(ideal_deceleration(problem) / kStandardGravity, 3),
             fx(problem.stroke_limit * 1e3, 2), "-", "-", "-"});
  for (const BoundRun& r : res.bounds) {
    const ValveBoundResult& b = r.bound;
    t.add_row({r.hardware, "Ipopt bound: any valve opening u(t) in [0, 1]",
               b.solved ? fx(b.peak_deceleration / kStandardGravity, 3) : "not solved",
               b.solved ? fx(b.final_stroke * 1e3, 2) : "-", b.status, std::to_string(b.iterations),
               fx(r.wall_time, 2)});
    t.add_row({r.hardware, fmt::format("relay as built, F_ref = {:.1f} N", r.force_ref),
               fx(r.relay.figures.peak_deceleration, 1.0 / kStandardGravity, 3),
               fx(r.relay.figures.stroke_used, 1e3, 2), "-", "-", "-"});
  }
  std::string md = fmt::format(
      "Direct collocation (trapezoidal, {} intervals, free final time) of MODEL.md 2-4 with a "
      "continuous valve opening u(t) in [0, 1] (A_v u(t)), impact of {} kg at {} m/s, the "
      "body stopped (v = 0) within the stroke limit of {} mm, minimising the peak "
      "deceleration (F_gas + F_f)/M; Ipopt with a limited-memory Hessian, started from the "
      "relay's trajectory. No relay on that hardware can do better (up to the collocation "
      "error); nothing can beat the ideal rectangular force.\n\n",
      res.spec.bound_intervals, problem.mass, v_top, problem.stroke_limit * 1e3);
  md += t.str();
  if (res.half_bound.solved) {
    md += fmt::format(
        "\nCollocation error: on the adaptive design's hardware the bound with {} intervals is "
        "{:.3f} g ({}); the difference is the order of the discretisation error of the table "
        "(trapezoidal rule, second order), so a relay within that of its bound is at it.\n",
        res.half_intervals, res.half_bound.peak_deceleration / kStandardGravity,
        res.half_bound.status);
  }
  return md;
}

std::string md_cost(const OptimizeResult& res, size_t plot_errors) {
  const DesignProblem& problem = res.problem();
  std::ostringstream md;
  md << "## Cost\n\n";
  md << fmt::format(
      "{} simulations in all ({} fixed, {} adaptive, the rest the global-stage comparison, the "
      "paper's device, the curves and the CVODE check); {} hit the switch cap of {} ({:.3f} % of "
      "the fast-path runs); {} threads; wall "
      "time {:.1f} s (fixed {:.1f} s, adaptive {:.1f} s); mean time inside simulate() per "
      "fast-path impact {:.1f} us (per thread, with whatever else shared the cores).\n\n",
      res.simulations, res.robust.fixed.simulations, res.robust.adaptive.simulations, res.capped,
      problem.max_valve_switches, 100.0 * res.capped / std::max<long>(1, res.fast_runs),
      res.threads, res.wall_time, res.robust.fixed.wall_time, res.robust.adaptive.wall_time,
      res.mean_sim_us);
  md << "Files: design.toml (fixed design, `paa simulate` runs it at the top speed), "
        "design_adaptive.toml (with its [controller.force_ref_schedule]), report.json, speeds.csv, "
        "history_*.csv, evaluations.csv (every evaluation, its design and responses), "
        "curves/*.csv; plots "
        "force_stroke_fixed.png, force_stroke_adaptive.png, absorbed_vs_speed.png, "
        "deceleration_vs_speed.png, stroke_vs_speed.png, schedule.png, history.png.\n";
  if (plot_errors > 0) md << "\nPlots not made: " << plot_errors << " (gnuplot).\n";
  if (!problem.base.warnings.empty()) {
    md << "\nWarnings (implausible values of the problem file):\n\n";
    for (const std::string& w : problem.base.warnings) md << "- " << w << "\n";
  }
  return md.str();
}

void check_written(const OptimizeResult& res) {
  PAA_CHECK(res.status == OptimizeStatus::kDone || res.status == OptimizeStatus::kNoFeasibleDesign,
            "only a finished optimisation is written");
}

std::vector<std::string> write_plots(const OptimizeResult& res, const std::string& dir) {
  const DesignProblem& problem = res.problem();
  std::vector<std::string> plot_errors;
  std::string err;
  auto plot = [&](const std::string& name, const std::string& title, const std::string& xl,
                  const std::string& yl, const std::vector<Curve>& curves) {
    if (!plot_lines(dir, name, title, xl, yl, curves, &err)) plot_errors.push_back(err);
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
        {"speeds.csv", "speed", "paper_deceleration_g", "paper device, 600 N", 1, 1, "linespoints"},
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
       {"history_adaptive.csv", "evaluation", "merit", "adaptive: each evaluation", 1, 1, "points"},
       {"history_adaptive.csv", "evaluation", "best", "adaptive: best feasible", 1, 1, "lines"}});
  return plot_errors;
}

}  // namespace

nlohmann::json to_json(const OptimizeResult& res) {
  check_written(res);
  const DesignProblem& problem = res.problem();
  const DesignPoint& paper_x = res.paper_point;
  return {
      {"format", "paa-optimize/1"},
      {"provenance", provenance_json(problem.base, res.spec.seed)},
      {"units", "SI: m, m^2, m^3, kg, s, N, Pa (absolute), m/s^2; margins (limit - value)/limit"},
      {"problem", problem_json(problem)},
      {"seed", res.spec.seed},
      {"evaluations_flag", res.spec.evaluations},
      {"fixed", mode_json(res.robust.fixed, res.fixed_cvode)},
      {"adaptive", mode_json(res.robust.adaptive, res.adaptive_cvode)},
      {"paper_device",
       {{"design", point_json(paper_x, true)},
        {"own_threshold", evaluation_json(res.paper_own)},
        {"best_fixed_threshold", res.paper_best_point[kVarForceRef]},
        {"best_fixed", evaluation_json(res.paper_fixed)},
        {"adaptive", evaluation_json(res.paper_adaptive)}}},
      {"ipopt_bound", bounds_json(res)},
      {"robust", robust_report_json(problem, res.robust, res.fixed_check, res.adaptive_check)},
      {"ideal_relay", ideal_report_json(res.ideal)},
      {"adaptive_schedule_nominal", evaluation_json(res.adaptive_nominal)},  // issue 12
      {"global_comparison", comparison_json(res.comparison)},
      {"simulations", res.simulations},
      {"too_many_switches", res.capped},
      {"mean_fast_simulation_time", res.mean_sim_us * 1e-6},
      {"wall_time", res.wall_time},
      {"threads", res.threads},
      {"warnings", problem.base.warnings}};
}

std::string optimize_report_md(const OptimizeResult& res, size_t plot_errors) {
  check_written(res);
  std::string md =
      md_problem_and_optimiser(res) + md_designs(res) + md_paper_device(res) + md_checks(res);
  if (res.spec.bound)
    md += "## The Ipopt bound: what any valve controller could do\n\n" + md_bound(res) + "\n\n";
  return md + md_cost(res, plot_errors);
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

std::string speeds_csv(const OptimizeResult& res) {
  const DesignProblem& problem = res.problem();
  const OptimizationResult& fixed_r = res.robust.fixed;
  const OptimizationResult& adaptive_r = res.robust.adaptive;
  CsvTable sp({"speed", "fixed_absorbed", "adaptive_absorbed", "paper_absorbed",
               "fixed_deceleration_g", "adaptive_deceleration_g", "paper_deceleration_g",
               "ideal_deceleration_g", "limit_deceleration_g", "fixed_stroke_mm",
               "adaptive_stroke_mm", "paper_stroke_mm", "limit_stroke_mm", "fixed_efficiency",
               "adaptive_efficiency", "fixed_force_ref", "adaptive_force_ref"});
  for (size_t i = 0; i < problem.speeds.size(); ++i) {
    const double v = problem.speeds[i];
    const ImpactFigures& f = fixed_r.evaluation.speeds[i].figures;
    const ImpactFigures& d = adaptive_r.evaluation.speeds[i].figures;
    const ImpactFigures& q = res.paper_own.speeds[i].figures;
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
  return sp.str();
}

std::optional<std::string> design_toml(const OptimizeResult& res) {
  const OptimizationResult& r = res.robust.fixed;
  if (!r.evaluation.feasible) return std::nullopt;
  const DesignProblem& problem = res.problem();
  Config c = design_config(problem, r.point, problem.speeds.back());
  c.note = fmt::format("paa optimize fixed-threshold design of {} (seed {})", problem.source,
                       res.spec.seed);
  return to_toml(c);
}

std::optional<std::string> design_adaptive_toml(const OptimizeResult& res) {
  const OptimizationResult& r = res.robust.adaptive;
  if (!r.evaluation.feasible) return std::nullopt;
  const DesignProblem& problem = res.problem();
  DesignPoint x = r.point;
  x[kVarForceRef] = r.force_refs.back();
  Config c = design_config(problem, x, problem.speeds.back());
  c.note = schedule_note(r);
  // issue 12: the schedule as the controller uses it ([controller.force_ref_schedule]).
  c.controller.schedule_speed = problem.speeds;
  c.controller.schedule_force_ref = r.force_refs;
  return to_toml(c);
}

std::vector<std::string> write_optimize(const OptimizeResult& res, const std::string& dir,
                                        const OptimizeWriteOptions& options) {
  check_written(res);
  const fs::path out(dir);
  make_directories((out / "curves").string());
  if (const auto t = design_toml(res)) write_file_atomic((out / "design.toml").string(), *t);
  if (const auto t = design_adaptive_toml(res))
    write_file_atomic((out / "design_adaptive.toml").string(), *t);
  for (size_t i = 0; i < res.fixed_curves.size(); ++i) {
    write_file_atomic((out / "curves" / fmt::format("fixed_{}.csv", i)).string(),
                      timeseries_csv(res.fixed_curves[i]));
    write_file_atomic((out / "curves" / fmt::format("adaptive_{}.csv", i)).string(),
                      timeseries_csv(res.adaptive_curves[i]));
  }
  write_file_atomic((out / "speeds.csv").string(), speeds_csv(res));
  write_file_atomic((out / "history_fixed.csv").string(), history_csv(res.robust.fixed));
  write_file_atomic((out / "history_adaptive.csv").string(), history_csv(res.robust.adaptive));
  const std::vector<std::string> plot_errors =
      options.plots ? write_plots(res, dir) : std::vector<std::string>{};
  write_file_atomic((out / "report.json").string(), json_text(to_json(res)));
  write_file_atomic((out / "report.md").string(), optimize_report_md(res, plot_errors.size()));
  return plot_errors;
}

}  // namespace paa
