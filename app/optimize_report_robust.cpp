// optimize_report_robust.cpp: report sections of robust design and of the controller as
// built (optimize_report_robust.h).
#include "app/optimize_report_robust.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/parameters.h"
#include "core/tables.h"
#include "core/text.h"
#include "studies/summary.h"

namespace paa {
namespace {

using nlohmann::json;

std::string fx(double v, int digits) { return fmt::format("{:.{}f}", v, digits); }

std::string distribution_text(const UncertainParameter& u) {
  auto value = [&](double v) {
    return u.relative ? fmt::format("{:+.3g} %", 100.0 * v) : fmt::format("{:.4g}", v);
  };
  if (u.distribution == Distribution::kUniform) {
    return fmt::format("uniform on [{}, {}]{}", value(u.min), value(u.max),
                       u.relative ? " of the nominal" : "");
  }
  return fmt::format("normal, mean {}, sigma {}, truncated at {} sigma (box [{}, {}]){}",
                     value(u.mean), value(u.sigma), u.truncation, value(u.min), value(u.max),
                     u.relative ? " of the nominal" : "");
}

// The worst margin per limit over the speeds, as "margin (v = .., case)".
std::string worst_cell(const DesignProblem& p, const WorstCaseSearch& s, int kind) {
  const SpeedWorstCases* at = nullptr;
  for (const SpeedWorstCases& sp : s.speeds) {
    if (!at || sp.worst[kind].value < at->worst[kind].value) at = &sp;
  }
  if (!at) return "";
  return fmt::format("{} at {} m/s{}", table_number(at->worst[kind].value), table_number(at->speed),
                     at->worst[kind].interior ? " (interior)" : "");
}

std::string worst_table(const DesignProblem& p, const WorstCaseSearch& fast,
                        const WorstCaseSearch& cvode) {
  MarkdownTable t(
      {"v [m/s]", "limit", "worst margin (fast)", "worst margin (CVODE)", "found", "worst case"});
  for (size_t i = 0; i < fast.speeds.size(); ++i) {
    for (int kind = 0; kind < kNumWorstKinds; ++kind) {
      const WorstCase& w = fast.speeds[i].worst[kind];
      const WorstCase* c = i < cvode.speeds.size() ? &cvode.speeds[i].worst[kind] : nullptr;
      t.add_row({table_number(fast.speeds[i].speed),
                 kind == kWorstAbsorbed ? "absorbed fraction (objective)" : worst_kind_name(kind),
                 table_number(w.value), c ? table_number(c->value) : "",
                 w.interior ? "line search" : "corner", case_label(p.uncertainty, w.c)});
    }
  }
  return t.str();
}

// Largest figure over the speeds (undefined where any is).
std::string max_cell(const DesignEvaluation& e, std::optional<double> ImpactFigures::*figure,
                     double scale) {
  double m = 0.0;
  for (const SpeedEvaluation& s : e.speeds) {
    const std::optional<double>& v = s.figures.*figure;
    if (!v) return "undefined (bottomed out or failed)";
    m = std::max(m, *v);
  }
  return table_number(m * scale);
}

int speeds_broken(const DesignEvaluation& e) {
  int n = 0;
  for (const SpeedEvaluation& s : e.speeds) n += s.feasible ? 0 : 1;
  return n;
}

long max_switches(const DesignEvaluation& e) {
  long n = 0;
  for (const SpeedEvaluation& s : e.speeds) n = std::max(n, s.valve_switches);
  return n;
}

}  // namespace

json uncertainty_json(const DesignProblem& p) {
  json params = json::array();
  for (const UncertainParameter& u : p.uncertainty) {
    params.push_back(
        {{"key", u.key},
         {"relative", u.relative},
         {"distribution", u.distribution == Distribution::kUniform ? "uniform" : "normal"},
         {"min", u.min},
         {"max", u.max},
         {"mean", u.mean},
         {"sigma", u.sigma},
         {"truncation", u.truncation}});
  }
  return params;
}

json problem_limits_json(const DesignProblem& p) {
  return {{"mass", p.mass},
          {"speeds", p.speeds},
          {"stroke_limit", p.stroke_limit},
          {"deceleration_limit", p.deceleration_limit},
          {"pressure_limit", p.pressure_limit},
          {"objective", objective_name(p.objective)},
          {"max_valve_switches", p.max_valve_switches},
          {"rtol", p.rtol},
          {"safety_margin", p.safety_margin}};
}

json case_json(const DesignProblem& p, const UncertainCase& c) {
  json j = json::object();
  for (size_t i = 0; i < p.uncertainty.size() && i < c.values.size(); ++i) {
    j[p.uncertainty[i].key] = c.values[i];
  }
  return j;
}

DisplayUnit design_variable_display(int index) {
  const std::string unit = design_variable_unit(index);
  if (unit == "m^3") return {"cm^3", 1e6};
  if (unit == "m^2") return {"mm^2", 1e6};
  if (unit == "Pa") return {"MPa", 1e-6};
  return {design_variable_unit(index), 1.0};
}

std::string robust_report_md(const DesignProblem& p, const RobustOptimization& r,
                             const DesignCheck& fc, const DesignCheck& ac) {
  if (!r.robust) return "";
  std::ostringstream md;
  md << "## Robust design: the load and the device as they vary\n\n";
  MarkdownTable u({"parameter", "unit", "meaning", "distribution"});
  for (const UncertainParameter& q : p.uncertainty) {
    const ParameterSpec* spec = find_parameter(q.key == "problem.mass" ? "test.mass" : q.key);
    u.add_row({q.key, spec ? spec->unit : "", spec ? spec->meaning : "", distribution_text(q)});
  }
  md << u.str() << "\n";
  md << fmt::format(
      "How the limits are kept at the worst case: (1) the fixed mode is optimised on the nominal "
      "problem (the centre of the box); (2) at its optimum and each speed the worst case of "
      "every limit and of the absorbed fraction is searched: the {} corners of the box and its "
      "centre, then from the worst of them a line search along each parameter in turn (6 "
      "interior points, golden-section refinement of an interior minimum), which finds an "
      "interior worst case where a margin is not monotone in a parameter; (3) those worst cases "
      "plus the centre are the working set, and both modes are optimised again with every limit "
      "kept (with the safety margin) in every case of the set and the objective the smallest "
      "absorbed fraction over speeds and cases; (4) the search of (2) is repeated at the new "
      "optima and, where a limit breaks outside the set, those cases join it and (3) runs again "
      "(at most the rounds asked for). The adaptive mode's inner force_ref scan has 12 points per "
      "half on the working set (24 on one case). Rounds run: {} (working sets of {} cases). Worst "
      "case search at the final designs: fixed {}, adaptive {}. A local search: the worst case "
      "is checked, not proven, by the CVODE re-runs and the fresh samples below.\n\n",
      1 << p.uncertainty.size(), r.cases_per_round.size(), fmt::join(r.cases_per_round, ", then "),
      r.fixed_holds ? "every limit kept" : "A LIMIT BREAKS",
      r.adaptive_holds ? "every limit kept" : "A LIMIT BREAKS");
  md << "Working set:\n\n";
  for (const UncertainCase& c : p.cases) md << "- " << case_label(p.uncertainty, c) << "\n";
  md << "\n";
  MarkdownTable o({"design", "worst-case objective (working set)", "mean absorbed (working set)",
                   "worst absorbed (search)", "mean absorbed (samples, CVODE)",
                   "worst limit margin (search, CVODE)"});
  auto min_margin = [](const WorstCaseSearch& s) {
    double m = 1e300;
    for (const SpeedWorstCases& sp : s.speeds) {
      for (int k = 0; k < kWorstAbsorbed; ++k) m = std::min(m, sp.worst[k].value);
    }
    return m;
  };
  auto min_absorbed = [](const WorstCaseSearch& s) {
    double m = 1e300;
    for (const SpeedWorstCases& sp : s.speeds) m = std::min(m, sp.worst[kWorstAbsorbed].value);
    return m;
  };
  o.add_row({"fixed threshold", fx(r.fixed.evaluation.objective, 4),
             fx(r.fixed.evaluation.mean_absorbed, 4), fx(min_absorbed(r.fixed_worst), 4),
             fc.samples.samples ? fx(fc.samples.mean_absorbed, 4) : "-",
             table_number(min_margin(fc.cvode_worst))});
  o.add_row({"adaptive threshold", fx(r.adaptive.evaluation.objective, 4),
             fx(r.adaptive.evaluation.mean_absorbed, 4), fx(min_absorbed(r.adaptive_worst), 4),
             ac.samples.samples ? fx(ac.samples.mean_absorbed, 4) : "-",
             table_number(min_margin(ac.cvode_worst))});
  md << "Objective: the worst-case smallest absorbed fraction over the speeds and the working "
        "set, its mean beside it; the search's worst absorbed fraction is over the whole box.\n\n"
     << o.str() << "\n";
  {
    // The nominal fixed optimum (round 0) over the same uncertainty: what designing for the
    // centre alone would have kept.
    double worst_margin = 1e300, worst_absorbed = 1e300;
    for (const SpeedWorstCases& sp : r.nominal_worst.speeds) {
      for (int k = 0; k < kWorstAbsorbed; ++k)
        worst_margin = std::min(worst_margin, sp.worst[k].value);
      worst_absorbed = std::min(worst_absorbed, sp.worst[kWorstAbsorbed].value);
    }
    md << fmt::format(
        "The nominal fixed optimum (round 0, designed for the centre of the box) for comparison: "
        "objective {:.4f} at the centre; over the box its worst absorbed fraction is {:.4f} and "
        "its worst limit margin {} ({}).\n\n",
        r.nominal_fixed.evaluation.objective, worst_absorbed, table_number(worst_margin),
        worst_margin >= 0 ? "every limit kept" : "a limit broken");
  }
  for (const auto& [name, check, fast] :
       {std::tuple<const char*, const DesignCheck*, const WorstCaseSearch*>{"Fixed threshold", &fc,
                                                                            &r.fixed_worst},
        {"Adaptive threshold", &ac, &r.adaptive_worst}}) {
    md << fmt::format("### {}: worst cases, fast path and CVODE (rtol 1e-9, no margin)\n\n", name);
    md << fmt::format(
        "CVODE at the worst cases: {}. Worst per limit over the speeds: stroke {}, "
        "deceleration {}, pressure {}.\n\n",
        check->worst_holds ? "every limit kept" : "A LIMIT BREAKS",
        worst_cell(p, check->cvode_worst, kWorstStroke),
        worst_cell(p, check->cvode_worst, kWorstDeceleration),
        worst_cell(p, check->cvode_worst, kWorstPressure));
    md << worst_table(p, *fast, check->cvode_worst) << "\n";
    const SampleCheck& s = check->samples;
    if (s.samples > 0) {
      MarkdownTable t({"limit", "samples breaking it", "of", "probability", "95 % upper bound"});
      const char* names[4] = {"stroke (or bottoming out)", "deceleration", "pressure",
                              "valve switches"};
      for (int k = 0; k < 4; ++k) {
        t.add_row({names[k], std::to_string(s.breaks[k]), std::to_string(s.samples),
                   fx(static_cast<double>(s.breaks[k]) / s.samples, 4), fx(s.upper[k], 4)});
      }
      t.add_row({"any limit (or a failed run)", std::to_string(s.any), std::to_string(s.samples),
                 fx(static_cast<double>(s.any) / s.samples, 4), fx(s.any_upper, 4)});
      md << fmt::format(
                "{} fresh samples of the uncertain parameters (seed {}), the design run on CVODE "
                "at "
                "every speed for each ({} runs): a sample breaks a limit when any speed does. "
                "Upper bound: one-sided 95 % Clopper-Pearson (exact binomial). Absorbed fraction "
                "over samples and speeds: smallest {:.4f}, mean {:.4f}.\n\n",
                s.samples, s.seed, s.runs, s.min_absorbed, s.mean_absorbed)
         << t.str() << "\n";
    }
  }
  return md.str();
}

json robust_report_json(const DesignProblem& p, const RobustOptimization& r, const DesignCheck& fc,
                        const DesignCheck& ac) {
  if (!r.robust) return nullptr;
  const json params = uncertainty_json(p);
  json cases = json::array();
  for (const UncertainCase& c : p.cases) cases.push_back(case_json(p, c));
  auto search_json = [&](const WorstCaseSearch& s) {
    json speeds = json::array();
    for (const SpeedWorstCases& sp : s.speeds) {
      json w = json::object();
      for (int k = 0; k < kNumWorstKinds; ++k) {
        w[worst_kind_name(k)] = {{"value", sp.worst[k].value},
                                 {"interior", sp.worst[k].interior},
                                 {"case", case_json(p, sp.worst[k].c)},
                                 {"status", outcome_name(sp.worst[k].e.outcome)}};
      }
      speeds.push_back({{"speed", sp.speed}, {"force_ref", sp.force_ref}, {"worst", w}});
    }
    return json{{"runs", s.runs}, {"speeds", speeds}};
  };
  auto sample_json = [](const SampleCheck& s) {
    return json{{"samples", s.samples},
                {"seed", s.seed},
                {"breaks_stroke", s.breaks[0]},
                {"breaks_deceleration", s.breaks[1]},
                {"breaks_pressure", s.breaks[2]},
                {"breaks_switches", s.breaks[3]},
                {"breaks_any", s.any},
                {"failed", s.failed},
                {"upper95_stroke", s.upper[0]},
                {"upper95_deceleration", s.upper[1]},
                {"upper95_pressure", s.upper[2]},
                {"upper95_switches", s.upper[3]},
                {"upper95_any", s.any_upper},
                {"min_absorbed", s.min_absorbed},
                {"mean_absorbed", s.mean_absorbed}};
  };
  auto design = [&](const OptimizationResult& o, const WorstCaseSearch& fast, bool holds,
                    const DesignCheck& c) {
    return json{{"objective_worst_case", o.evaluation.objective},
                {"mean_absorbed", o.evaluation.mean_absorbed},
                {"worst_cases_fast", search_json(fast)},
                {"worst_cases_hold_fast", holds},
                {"worst_cases_cvode", search_json(c.cvode_worst)},
                {"worst_cases_hold_cvode", c.worst_holds},
                {"samples_cvode", sample_json(c.samples)}};
  };
  return json{{"uncertainty", params},
              {"working_set", cases},
              {"cases_per_round", r.cases_per_round},
              {"nominal_fixed_objective", r.nominal_fixed.evaluation.objective},
              {"fixed", design(r.fixed, r.fixed_worst, r.fixed_holds, fc)},
              {"adaptive", design(r.adaptive, r.adaptive_worst, r.adaptive_holds, ac)}};
}

std::string active_bounds_md(const DesignProblem& p, const OptimizationResult& fixed,
                             const OptimizationResult& adaptive) {
  std::string out;
  for (const auto& [name, r] : {std::pair<const char*, const OptimizationResult*>{"fixed", &fixed},
                                {"adaptive", &adaptive}}) {
    for (int i = 0; i < kNumDesignVariables; ++i) {
      const VariableBounds& b = p.bounds[i];
      if (!b.free() || (i == kVarForceRef && r == &adaptive)) continue;
      const double x = r->point[i], span = b.max - b.min;
      // Assumption: within 0.1 % of the range from a bound is on it.
      const char* which = x <= b.min + 1e-3 * span   ? "minimum"
                          : x >= b.max - 1e-3 * span ? "maximum"
                                                     : nullptr;
      if (which == nullptr) continue;
      const DisplayUnit d = design_variable_display(i);
      out += fmt::format(
          "- **{} design: {} = {} {} is at its {} ({})**: the optimum leans on this bound; "
          "COBYLA gives no multiplier, so what widening it buys is measured by re-running with "
          "[design] {} widened (the objective can only stay or improve).\n",
          name, design_variable_name(i), table_number(x * d.scale), d.unit, which,
          table_number((which[1] == 'i' ? b.min : b.max) * d.scale), design_variable_name(i));
    }
  }
  if (!out.empty()) out = "Active bounds:\n\n" + out + "\n";
  return out;
}

std::string ideal_report_md(const DesignProblem& p, const OptimizationResult& fixed,
                            const OptimizationResult& adaptive, const IdealComparison& d) {
  if (!d.done) return "";
  std::ostringstream md;
  const Controller& c = p.base.controller;
  md << "## The ideal relay against the controller as built\n\n";
  md << fmt::format(
      "The problem's controller: sampled every {} ms, valve dead time {} ms, minimum dwell {} "
      "ms, at most {} valve switches per impact. The ideal relay (continuous, no dead time, no "
      "dwell) is what the optimiser promised before. Rows: a design, the controller it is "
      "simulated with, and the cases (centre: the nominal load and device; working set: the "
      "worst over it).\n\n",
      table_number(c.sample_period * 1e3), table_number(c.delay * 1e3),
      table_number(c.min_dwell * 1e3), p.max_valve_switches);
  MarkdownTable t({"design", "controller", "cases", "objective", "limits", "speeds broken",
                   "a_peak max [g]", "stroke max [mm]", "switches max"});
  const bool robust = !p.cases.empty();
  const char* set = robust ? "working set" : "nominal";
  auto row = [&](const std::string& design, const std::string& controller, const std::string& cases,
                 const DesignEvaluation& e) {
    t.add_row({design, controller, cases, fx(e.objective, 4), e.feasible ? "kept" : "BROKEN",
               std::to_string(speeds_broken(e)),
               max_cell(e, &ImpactFigures::peak_deceleration, 1.0 / kStandardGravity),
               max_cell(e, &ImpactFigures::stroke_used, 1e3), std::to_string(max_switches(e))});
  };
  row("ideal-relay optimum, fixed", "ideal relay (its promise)", "centre",
      d.ideal_fixed.evaluation);
  row("ideal-relay optimum, fixed", "as built", "centre", d.ideal_fixed_real);
  if (robust) row("ideal-relay optimum, fixed", "as built", set, d.ideal_fixed_real_cases);
  row("this design, fixed", "ideal relay", set, d.fixed_ideal);
  row("this design, fixed", "as built", set, fixed.evaluation);
  row("ideal-relay optimum, adaptive", "ideal relay (its promise)", "centre",
      d.ideal_adaptive.evaluation);
  row("ideal-relay optimum, adaptive", "as built", "centre", d.ideal_adaptive_real);
  if (robust) row("ideal-relay optimum, adaptive", "as built", set, d.ideal_adaptive_real_cases);
  row("this design, adaptive", "ideal relay, same schedule", set, d.adaptive_ideal);
  row("this design, adaptive", "as built", set, adaptive.evaluation);
  md << t.str() << "\n";
  md << "The ideal-relay optimum is the optimum of the nominal problem with the ideal relay "
        "(the same optimiser; the adaptive mode with a third of its budget); \"as built\" "
        "re-simulates it with the problem's "
        "controller (the adaptive one with its schedule).\n\n";
  return md.str();
}

json ideal_report_json(const IdealComparison& d) {
  if (!d.done) return nullptr;
  auto ev = [](const DesignEvaluation& e) {
    return json{{"objective", e.objective},
                {"feasible", e.feasible},
                {"speeds_broken", speeds_broken(e)},
                {"max_switches", max_switches(e)}};
  };
  return json{{"this_fixed_ideal_relay", ev(d.fixed_ideal)},
              {"this_adaptive_ideal_relay", ev(d.adaptive_ideal)},
              {"ideal_optimum_fixed", ev(d.ideal_fixed.evaluation)},
              {"ideal_optimum_adaptive", ev(d.ideal_adaptive.evaluation)},
              {"ideal_optimum_fixed_as_built", ev(d.ideal_fixed_real)},
              {"ideal_optimum_adaptive_as_built", ev(d.ideal_adaptive_real)},
              {"ideal_optimum_fixed_as_built_cases", ev(d.ideal_fixed_real_cases)},
              {"ideal_optimum_adaptive_as_built_cases", ev(d.ideal_adaptive_real_cases)},
              {"ideal_fixed_design", d.ideal_fixed.point},
              {"ideal_adaptive_design", d.ideal_adaptive.point},
              {"ideal_adaptive_force_refs", d.ideal_adaptive.force_refs}};
}

}  // namespace paa
