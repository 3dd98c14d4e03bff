// optimize_report.cpp: the files of `paa optimize` from its result (app/optimize_report.h).
#include "app/optimize_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "app/io.h"
#include "app/optimize_report_robust.h"
#include "app/plots.h"
#include "app/report_json.h"
#include "core/check.h"
#include "core/config.h"
#include "core/tables.h"
#include "core/text.h"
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

// A figure in a Markdown cell with 4 significant figures (core/text.h table_number), empty
// where undefined.
std::string tn(const std::optional<double>& v, double scale = 1.0) {
  return v ? table_number(*v * scale) : std::string();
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
      return figure ? table_number(m) : std::string();
    };
    t.add_row({table_number(e.speed), table_number(e.force_ref), outcome_name(e.outcome),
               tn(f.stroke_used, 1e3), tn(f.peak_deceleration, 1.0 / kStandardGravity),
               fx(f.absorbed_fraction, 1.0, 4), fx(f.force_stroke_efficiency, 1.0, 4),
               tn(f.peak_pressure, 1e-6), std::to_string(e.valve_switches),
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
    const DisplayUnit d = design_variable_display(i);
    t.add_row({design_variable_name(i), d.unit, table_number(b.min * d.scale),
               table_number(b.max * d.scale), table_number(fixed_r.point[i] * d.scale),
               i == kVarForceRef ? "schedule below" : table_number(adaptive_r.point[i] * d.scale)});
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

// The local stage's starts (issue 12 item 6, the spread of optima): where each began and what
// its own evaluations reached.
json starts_json(const OptimizationResult& r) {
  json starts = json::array();
  for (const StartResult& s : r.starts) {
    starts.push_back({{"start", point_json(s.start, r.mode == ThresholdMode::kFixed)},
                      {"design", point_json(s.point, r.mode == ThresholdMode::kFixed)},
                      {"objective", s.evaluation.objective},
                      {"feasible", s.evaluation.feasible},
                      {"violation", s.evaluation.violation},
                      {"evaluations", s.evaluations}});
  }
  return starts;
}

json mode_json(const OptimizationResult& r, const DesignEvaluation& cv) {
  return json{{"design", point_json(r.point, r.mode == ThresholdMode::kFixed)},
              {"starts", starts_json(r)},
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
  json j = problem_limits_json(problem);
  j["source"] = problem.source;
  j["bounds"] = bounds;
  j["effects"] = effects_json(problem.base.effects);
  return j;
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
               std::to_string(c.too_many_switches), table_number(c.wall_time)});
  }
  return t.str();
}

// The sampled speeds for people: "1.5, 2, ..." (4 significant figures each).
std::string speeds_text(const std::vector<double>& speeds) {
  std::string s;
  for (double v : speeds) s += (s.empty() ? "" : ", ") + table_number(v);
  return s;
}

// Multistart (issue 12 item 6): each start of the local stage of the designs' optimisation (the
// last robust round's) and what it reached, per mode, with the spread of the optima.
std::string md_multistart(const OptimizeResult& res) {
  std::ostringstream md;
  md << "### Multistart: the spread of optima\n\n"
        "The local stage starts from several distinct best points of the global stage (more than "
        "0.05 apart on the unit cube); the design is the best any start reached. Per start, "
        "the best its own evaluations reached (the optimisation that made the designs, on its "
        "working set of cases):\n\n";
  MarkdownTable t({"mode", "start", "objective", "feasible", "evaluations"});
  for (const OptimizationResult* r : {&res.robust.fixed, &res.robust.adaptive}) {
    const char* mode = r->mode == ThresholdMode::kFixed ? "fixed" : "adaptive";
    double lo = 0.0, hi = 0.0;
    int feasible = 0;
    for (size_t i = 0; i < r->starts.size(); ++i) {
      const StartResult& s = r->starts[i];
      t.add_row({mode, std::to_string(i + 1), fx(s.evaluation.objective, 4),
                 s.evaluation.feasible ? "yes" : "no", std::to_string(s.evaluations)});
      if (!s.evaluation.feasible) continue;
      lo = feasible == 0 ? s.evaluation.objective : std::min(lo, s.evaluation.objective);
      hi = feasible == 0 ? s.evaluation.objective : std::max(hi, s.evaluation.objective);
      ++feasible;
    }
    md << fmt::format(
        "- {}: {} starts, {} feasible{}.\n", mode, r->starts.size(), feasible,
        feasible > 0 ? fmt::format(", objective {:.4f} to {:.4f} (spread {:.4f})", lo, hi, hi - lo)
                     : std::string());
  }
  md << "\n" << t.str() << "\n";
  return md.str();
}

// The problem, the optimiser and the measured comparison of the global stage.
std::string md_problem_and_optimiser(const OptimizeResult& res) {
  const DesignProblem& problem = res.problem();
  const OptimizerSettings& fixed_s = res.fixed_settings;
  std::ostringstream md;
  md << "# Design optimisation: `paa optimize`\n\n";
  md << provenance_text(provenance_json(problem.base, res.spec.seed)) << "\n\n";
  md << fmt::format(
      "Problem: {}. Body mass {} kg; impact speeds {} m/s ({} points); limits: stroke {} mm, "
      "peak deceleration {} m/s^2 ({} g), peak chamber pressure {} MPa (absolute). "
      "Objective: {} (larger is better). Fast path (DOPRI5) at rtol {}, a safety margin of "
      "{} (relative) kept on every limit; a relay switching more than {} times in one impact "
      "counts as infeasible.\n\n",
      problem.source, table_number(problem.mass), speeds_text(problem.speeds),
      problem.speeds.size(), table_number(problem.stroke_limit * 1e3),
      table_number(problem.deceleration_limit),
      table_number(problem.deceleration_limit / kStandardGravity),
      table_number(problem.pressure_limit * 1e-6), objective_name(problem.objective),
      table_number(problem.rtol), table_number(problem.safety_margin), problem.max_valve_switches);
  // Issue 12 item 5: which model the design was made on (a calibrated.toml of paa diagnose as
  // the problem's device tables brings its named effects).
  md << fmt::format("Device model designed on: the device tables of {}; effects: {}.\n\n",
                    problem.source, effects_text(problem.base.effects));
  md << fmt::format(
      "Optimiser: NLopt {} global stage ({} evaluations fixed, {} adaptive) on the penalised "
      "objective, LN_COBYLA polish ({} / {} evaluations) with one inequality per speed and "
      "limit; fixed mode: from each of the {} best distinct global points a 1-D force_ref scan ({} "
      "evaluations) then COBYLA, and a last scan of the best. Adaptive mode: force_ref "
      "chosen per speed by an inner 1-D search (scan + 2 refinement rounds + golden section), "
      "COBYLA from each of the {} best distinct global points. Seed {}.\n\n",
      res.robust.fixed.global_algorithm, fixed_s.global_evaluations,
      res.adaptive_settings.global_evaluations, fixed_s.local_evaluations,
      res.adaptive_settings.local_evaluations, fixed_s.starts, fixed_s.scan_evaluations,
      res.adaptive_settings.starts, res.spec.seed);
  md << "The global stage is chosen by measurement: the table below runs the fixed mode with "
        "each NLopt global algorithm at the same budgets (the stochastic ones at three seeds). "
     << comparison_spread(res.comparison) << ".\n\n";
  md << "### The global stage, measured (fixed mode, same budgets)\n\n"
     << comparison_table(res.comparison)
     << "\n\"best after global\": the best design of the global stage alone, before COBYLA and "
        "the force_ref scan.\n\n";
  md << md_multistart(res);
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
    t.add_row({table_number(v), fx(af, 1.0, 4), fx(aa, 1.0, 4), fx(gain, 1.0, 4),
               tn(fe.speeds[i].figures.peak_deceleration, 1.0 / kStandardGravity),
               tn(ae.speeds[i].figures.peak_deceleration, 1.0 / kStandardGravity),
               table_number(v * v / (2 * problem.stroke_limit) / kStandardGravity)});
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
      "## The paper's device on the same impacts\n\nMODEL.md table device (V_C0 = {} cm^3, "
      "V_D0 = {} cm^3, p_init = {} MPa, A_v = {} mm^2, dF = {} N).\n\nWith its F_ref = {} N:\n\n",
      table_number(x[kVarVolumeC0] * 1e6), table_number(x[kVarVolumeD0] * 1e6),
      table_number(x[kVarInitialPressure] * 1e-6), table_number(x[kVarValveArea] * 1e6),
      table_number(x[kVarHysteresis]), table_number(x[kVarForceRef]));
  md << speed_table(res.paper_own) << "\n";
  md << fmt::format("With the best fixed threshold for it ({} N, objective {:.4f}, {}):\n\n",
                    table_number(res.paper_best_point[kVarForceRef]), res.paper_fixed.objective,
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
             table_number(ideal_deceleration(problem) / kStandardGravity),
             table_number(problem.stroke_limit * 1e3), "-", "-", "-"});
  for (const BoundRun& r : res.bounds) {
    const ValveBoundResult& b = r.bound;
    t.add_row({r.hardware, "Ipopt bound: any valve opening u(t) in [0, 1]",
               b.solved ? table_number(b.peak_deceleration / kStandardGravity) : "not solved",
               b.solved ? table_number(b.final_stroke * 1e3) : "-", b.status,
               std::to_string(b.iterations), table_number(r.wall_time)});
    t.add_row({r.hardware, fmt::format("relay as built, F_ref = {} N", table_number(r.force_ref)),
               tn(r.relay.figures.peak_deceleration, 1.0 / kStandardGravity),
               tn(r.relay.figures.stroke_used, 1e3), "-", "-", "-"});
  }
  std::string md = fmt::format(
      "Direct collocation (trapezoidal, {} intervals, free final time) of MODEL.md 2-4 with a "
      "continuous valve opening u(t) in [0, 1] (A_v u(t)), impact of {} kg at {} m/s, the "
      "body stopped (v = 0) within the stroke limit of {} mm, minimising the peak "
      "deceleration (F_gas + F_f)/M; Ipopt with a limited-memory Hessian, started from the "
      "relay's trajectory. No relay on that hardware can do better (up to the collocation "
      "error); nothing can beat the ideal rectangular force.\n\n",
      res.spec.bound_intervals, table_number(problem.mass), table_number(v_top),
      table_number(problem.stroke_limit * 1e3));
  md += t.str();
  if (res.half_bound.solved) {
    md += fmt::format(
        "\nCollocation error: on the adaptive design's hardware the bound with {} intervals is "
        "{} g ({}); the difference is the order of the discretisation error of the table "
        "(trapezoidal rule, second order), so a relay within that of its bound is at it.\n",
        res.half_intervals, table_number(res.half_bound.peak_deceleration / kStandardGravity),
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
  if (res.resume.resumed) {
    // Resume (issue 12 item 6): the figures above are those of the whole run (the logged
    // evaluations' simulations counted as if run again).
    md << fmt::format(
        "Resumed from the evaluation log of an interrupted run ({}): {} of its {} evaluations "
        "taken instead of simulated, {} simulations saved{}.\n\n",
        res.resume.log, res.resume.replayed, res.resume.logged, res.resume.simulations_saved,
        res.resume.diverged ? "; the run diverged from the log, the rest was simulated" : "");
  }
  md << "Files: design.toml (fixed design, `paa simulate` runs it at the top speed), "
        "design_adaptive.toml (with its [controller.force_ref_schedule]), report.json, speeds.csv, "
        "history_*.csv, evaluations.csv (every evaluation, its design and responses, what a "
        "resume replays), "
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

// The plots' key: outside the plot area, right of it, so that it never covers the data.
constexpr const char* kKeyOutside = "outside right top";
// Above this many curves the default colours repeat (gnuplot cycles 8): a colour ramp by speed.
constexpr size_t kMaxDistinctCurves = 8;
// Eight colours that stay apart on white (ColorBrewer Dark2: no pale yellow, unlike gnuplot's
// default 5th colour), one per speed up to kMaxDistinctCurves.
constexpr const char* kDistinctColours[kMaxDistinctCurves] = {
    "#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666"};

// The label of a limit drawn as a horizontal line (its curve, from speeds.csv) at y (display
// units), just above the line at the left.
std::string horizontal_limit_label(double y, const std::string& label) {
  return "set label " + gnuplot_quote(label) + " at graph 0.02, first " + format_number(y) +
         " offset 0, 0.8 front\n";
}

// A limit as a labelled vertical dashed line at x (display units) across the plot.
std::string vertical_limit(double x, const std::string& label) {
  const std::string at = format_number(x);
  return "set arrow from first " + at + ", graph 0 to first " + at +
         ", graph 1 nohead dt 2 lw 2 lc rgb 'black' front\n" + "set label " + gnuplot_quote(label) +
         " at first " + at + ", graph 0.96 right offset -0.8, 0 front\n";
}

// The largest of a limit and the defined figures (display units: `scale` times SI).
double largest(double limit, const std::vector<const DesignEvaluation*>& evaluations,
               std::optional<double> ImpactFigures::*figure, double scale) {
  double m = limit;
  for (const DesignEvaluation* e : evaluations) {
    for (const SpeedEvaluation& s : e->speeds) {
      if (const std::optional<double>& v = s.figures.*figure) m = std::max(m, *v * scale);
    }
  }
  return m;
}

// The y range [0, top] with headroom above the largest value (the limit's line and its label
// stay inside the plot, not on its border). Assumption: 15 % headroom is enough for the label.
std::string y_headroom(double largest_value) {
  return "set yrange [0:" + format_number(1.15 * largest_value) + "]\n";
}

// Force-stroke curves of one mode: one curve per speed, the stroke limit as a vertical line;
// more than kMaxDistinctCurves speeds are coloured by a ramp keyed by speed (a colour box names
// it) instead of a key entry each.
bool plot_force_stroke(const OptimizeResult& res, const std::string& dir, const char* mode,
                       const std::vector<Trajectory>& trajectories, std::string* err) {
  const DesignProblem& problem = res.problem();
  const double limit_mm = problem.stroke_limit * 1e3;
  double z_max = limit_mm;
  for (const Trajectory& t : trajectories)
    for (const Sample& s : t.samples) z_max = std::max(z_max, s.z * 1e3);
  const bool ramp = problem.speeds.size() > kMaxDistinctCurves;
  std::string pre = "set xrange [0:" + format_number(1.05 * z_max) + "]\n" +
                    vertical_limit(limit_mm, "stroke limit " + table_number(limit_mm) + " mm");
  if (ramp) {
    const double lo = problem.speeds.front(), hi = problem.speeds.back();
    // Viridis-like, its pale yellow end left out (it vanishes on white).
    pre +=
        "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#b8a000')\n"
        "set cbrange [" +
        format_number(lo) + ":" + format_number(hi > lo ? hi : lo + 1.0) + "]\n" +
        "set cblabel 'impact speed [m/s]'\nset colorbox\n";
  }
  std::vector<Curve> curves;
  for (size_t i = 0; i < problem.speeds.size(); ++i) {
    const std::string speed = table_number(problem.speeds[i]);
    curves.push_back({fmt::format("curves/{}_{}.csv", mode, i), timeseries_column::kDisplacement,
                      timeseries_column::kForce, ramp ? "" : speed + " m/s", 1e3, 1.0, "lines",
                      ramp ? "lc palette cb " + format_number(problem.speeds[i])
                           : std::string("lc rgb '") + kDistinctColours[i] + "'"});
  }
  const PlotStyle style(900, 600, ramp ? "off" : kKeyOutside, 1.5, /*x_tight=*/false, pre);
  return plot_lines(dir, fmt::format("force_stroke_{}", mode),
                    fmt::format("Force-stroke curves, {} threshold (M = {} kg)", mode,
                                table_number(problem.mass)),
                    "stroke z [mm]", "force F_e [N]", curves, err, style);
}

// history.png: the feasible evaluations' objective and the running best feasible per mode
// (top), the infeasible evaluations' constraint violation on a log axis (bottom).
bool plot_history(const OptimizeResult& res, const std::string& dir, std::string* err) {
  struct Run {
    const char* file;
    const char* mode;
    const char* colour;       // of the evaluations
    const char* best_colour;  // of the best-so-far line: darker, to stand out of its points
    const OptimizationResult* r;
  };
  const Run runs[2] = {
      {"history_fixed.csv", "fixed", "#6baed6", "#08306b", &res.robust.fixed},
      {"history_adaptive.csv", "adaptive", "#fc9272", "#a50f15", &res.robust.adaptive}};
  // A panel with no point at all makes gnuplot fail: such a panel says so instead.
  size_t feasible = 0, infeasible = 0, evaluations = 1;
  for (const Run& run : runs) {
    for (const HistoryEntry& h : run.r->history) {
      (h.violation == 0.0 ? feasible : infeasible) += 1;
      evaluations = std::max<size_t>(evaluations, h.evaluation);
    }
  }
  const std::string ev = "(column('evaluation [-]'))";
  std::string s = gnuplot_png_terminal(900, 800);
  s += "set datafile separator ','\nset datafile columnheaders\n";
  s += "set multiplot layout 2,1 title " +
       gnuplot_quote(fmt::format("Optimiser history ({} objective; evaluations in run order)",
                                 objective_name(res.problem().objective))) +
       "\n";
  // The same margins on both panels (their keys differ in width), the key right of them; a
  // little room above the best objective so that its line is not on the border.
  s += "set grid\nset key outside right top\nset lmargin 12\nset rmargin at screen 0.72\n";
  // Log evaluation axis: the adaptive run (a tenth of the fixed one's evaluations) and the early
  // progress of both stay readable beside the fixed run's thousands.
  s += "set logscale x\n";
  s += "set offsets 0, 0, graph 0.05, 0\nset xrange [1:" + std::to_string(evaluations) + "]\n";
  s += "set xlabel 'evaluation [-] (log)'\nset ylabel 'objective [-]'\n";
  s += "set title 'feasible evaluations (points) and the best feasible design so far (line)'\n";
  std::vector<std::string> top, lines, bottom;  // the best-so-far lines drawn over the points
  for (const Run& run : runs) {
    const std::string f = gnuplot_file(run.file), lc = std::string(" lc rgb '") + run.colour + "'";
    top.push_back(f + " using " + ev +
                  ":(column('violation [-]') == 0 ? column('objective [-]') : 1/0) with points "
                  "pt 7 ps 0.5" +
                  lc + " title " + gnuplot_quote(std::string(run.mode) + ": feasible"));
    lines.push_back(f + " using " + ev +
                    ":(column('best_feasible [-]') == 1 ? column('best_objective [-]') : 1/0) "
                    "with steps lw 2.5 lc rgb '" +
                    run.best_colour + "'" + " title " +
                    gnuplot_quote(std::string(run.mode) + ": best so far"));
    bottom.push_back(f + " using " + ev +
                     ":(column('violation [-]') > 0 ? column('violation [-]') : 1/0) with points "
                     "pt 7 ps 0.5" +
                     lc + " title " + gnuplot_quote(std::string(run.mode) + ": infeasible"));
  }
  auto panel = [&](size_t points, const std::vector<std::string>& elements, const char* none) {
    if (points == 0) {
      s += "set yrange [0:1]\nset label 1 " + gnuplot_quote(none) +
           " at graph 0.5, graph 0.5 center\nplot NaN notitle\nunset label 1\n"
           "set autoscale y\n";
      return;
    }
    s += "plot " + fmt::format("{}", fmt::join(elements, ", \\\n     ")) + "\n";
  };
  top.insert(top.end(), lines.begin(), lines.end());
  panel(feasible, top, "no feasible evaluation");
  s += "set title 'infeasible evaluations: their constraint violation (sum over the speeds)'\n";
  s += "set ylabel 'violation [-]'\nset logscale y\n";
  panel(infeasible, bottom, "no infeasible evaluation");
  s += "unset multiplot\n";
  return run_gnuplot(dir, "history", s, err);
}

std::vector<std::string> write_plots(const OptimizeResult& res, const std::string& dir) {
  const DesignProblem& problem = res.problem();
  std::vector<std::string> plot_errors;
  std::string err;
  auto plot = [&](const std::string& name, const std::string& title, const std::string& xl,
                  const std::string& yl, const std::vector<Curve>& curves,
                  const std::string& preamble = "") {
    const PlotStyle style(900, 600, kKeyOutside, 1.5, /*x_tight=*/true, preamble);
    if (!plot_lines(dir, name, title, xl, yl, curves, &err, style)) plot_errors.push_back(err);
  };
  if (!plot_force_stroke(res, dir, "fixed", res.fixed_curves, &err)) plot_errors.push_back(err);
  if (!plot_force_stroke(res, dir, "adaptive", res.adaptive_curves, &err))
    plot_errors.push_back(err);
  const std::vector<const DesignEvaluation*> shown = {
      &res.robust.fixed.evaluation, &res.robust.adaptive.evaluation, &res.paper_own};
  const double g = 1.0 / kStandardGravity;
  const std::string v = "speed [m/s]";
  plot("absorbed_vs_speed", "Absorbed fraction against impact speed", "impact speed [m/s]",
       "absorbed fraction [-]",
       {{"speeds.csv", v, "fixed_absorbed [-]", "fixed threshold", 1, 1, "linespoints"},
        {"speeds.csv", v, "adaptive_absorbed [-]", "adaptive threshold", 1, 1, "linespoints"},
        {"speeds.csv", v, "paper_absorbed [-]", "paper device, 600 N", 1, 1, "linespoints"}},
       "set yrange [0:1.05]\n");  // a fraction: 1 below the top border
  const double limit_g = problem.deceleration_limit * g;
  const double ideal_g = ideal_deceleration(problem) * g;
  plot(
      "deceleration_vs_speed", "Peak deceleration against impact speed", "impact speed [m/s]",
      "peak deceleration [g]",
      {{"speeds.csv", v, "fixed_deceleration [m/s^2]", "fixed threshold", 1, g, "linespoints"},
       {"speeds.csv", v, "adaptive_deceleration [m/s^2]", "adaptive threshold", 1, g,
        "linespoints"},
       {"speeds.csv", v, "paper_deceleration [m/s^2]", "paper device, 600 N", 1, g, "linespoints"},
       {"speeds.csv", v, "ideal_deceleration [m/s^2]", "ideal v^2/(2 s_lim)", 1, g, "lines",
        "dt 3 lc rgb 'gray40'"},
       {"speeds.csv", v, "limit_deceleration [m/s^2]",
        "deceleration limit " + table_number(limit_g) + " g", 1, g, "lines",
        "dt 2 lc rgb 'black'"}},
      y_headroom(std::max(ideal_g, largest(limit_g, shown, &ImpactFigures::peak_deceleration, g))) +
          horizontal_limit_label(limit_g, "deceleration limit " + table_number(limit_g) + " g"));
  const double limit_mm = problem.stroke_limit * 1e3;
  plot("stroke_vs_speed", "Stroke used against impact speed", "impact speed [m/s]",
       "stroke used [mm]",
       {{"speeds.csv", v, "fixed_stroke [m]", "fixed threshold", 1, 1e3, "linespoints"},
        {"speeds.csv", v, "adaptive_stroke [m]", "adaptive threshold", 1, 1e3, "linespoints"},
        {"speeds.csv", v, "paper_stroke [m]", "paper device, 600 N", 1, 1e3, "linespoints"},
        {"speeds.csv", v, "limit_stroke [m]", "stroke limit " + table_number(limit_mm) + " mm", 1,
         1e3, "lines", "dt 2 lc rgb 'black'"}},
       y_headroom(largest(limit_mm, shown, &ImpactFigures::stroke_used, 1e3)) +
           horizontal_limit_label(limit_mm, "stroke limit " + table_number(limit_mm) + " mm"));
  plot("schedule", "Force threshold against impact speed", "impact speed [m/s]", "force_ref [N]",
       {{"speeds.csv", v, "adaptive_force_ref [N]", "adaptive schedule", 1, 1, "linespoints"},
        {"speeds.csv", v, "fixed_force_ref [N]", "fixed threshold", 1, 1, "lines"}});
  if (!plot_history(res, dir, &err)) plot_errors.push_back(err);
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
      {"resume", res.resume.resumed
                     ? nlohmann::json{{"log", res.resume.log},
                                      {"logged", res.resume.logged},
                                      {"replayed", res.resume.replayed},
                                      {"simulations_saved", res.resume.simulations_saved},
                                      {"diverged", res.resume.diverged}}
                     : nlohmann::json()},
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

// History: every evaluation's objective and violation (feasible: violation 0, design_problem.h)
// and the best feasible objective so far (best_feasible 0 before any feasible design).
std::string history_csv(const OptimizationResult& r) {
  CsvTable t({"evaluation [-]", "stage", "objective [-]", "violation [-]", "best_objective [-]",
              "best_feasible [-]"});
  for (const HistoryEntry& h : r.history) {
    t.add_row({std::to_string(h.evaluation), h.stage, format_number(h.objective),
               format_number(h.violation), format_number(h.best_objective),
               h.best_feasible ? "1" : "0"});
  }
  return t.str();
}

std::string speeds_csv(const OptimizeResult& res) {
  const DesignProblem& problem = res.problem();
  const OptimizationResult& fixed_r = res.robust.fixed;
  const OptimizationResult& adaptive_r = res.robust.adaptive;
  // SI, the unit in each column's name (as tradeoffs.csv); the plots scale to mm and g.
  CsvTable sp({"speed [m/s]", "fixed_absorbed [-]", "adaptive_absorbed [-]", "paper_absorbed [-]",
               "fixed_deceleration [m/s^2]", "adaptive_deceleration [m/s^2]",
               "paper_deceleration [m/s^2]", "ideal_deceleration [m/s^2]",
               "limit_deceleration [m/s^2]", "fixed_stroke [m]", "adaptive_stroke [m]",
               "paper_stroke [m]", "limit_stroke [m]", "fixed_efficiency [-]",
               "adaptive_efficiency [-]", "fixed_force_ref [N]", "adaptive_force_ref [N]"});
  for (size_t i = 0; i < problem.speeds.size(); ++i) {
    const double v = problem.speeds[i];
    const ImpactFigures& f = fixed_r.evaluation.speeds[i].figures;
    const ImpactFigures& d = adaptive_r.evaluation.speeds[i].figures;
    const ImpactFigures& q = res.paper_own.speeds[i].figures;
    sp.add_row({format_number(v), figure_cell(f.absorbed_fraction),
                figure_cell(d.absorbed_fraction), figure_cell(q.absorbed_fraction),
                figure_cell(f.peak_deceleration), figure_cell(d.peak_deceleration),
                figure_cell(q.peak_deceleration), format_number(v * v / (2 * problem.stroke_limit)),
                format_number(problem.deceleration_limit), figure_cell(f.stroke_used),
                figure_cell(d.stroke_used), figure_cell(q.stroke_used),
                format_number(problem.stroke_limit), figure_cell(f.force_stroke_efficiency),
                figure_cell(d.force_stroke_efficiency), format_number(fixed_r.force_refs[i]),
                format_number(adaptive_r.force_refs[i])});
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
