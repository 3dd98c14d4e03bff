// tradeoffs_report.cpp: write_tradeoffs, the report of a TradeoffResult (app/tradeoffs_report.h).
#include "app/tradeoffs_report.h"

#include <fmt/format.h>

#include <filesystem>

#include "app/io.h"
#include "app/optimize_report_robust.h"
#include "app/plots.h"
#include "app/report_json.h"
#include "core/tables.h"
#include "core/text.h"

namespace paa {

namespace {

nlohmann::json mode_json(const TradeoffMode& m, bool adaptive) {
  nlohmann::json j;
  j["feasible"] = m.feasible;
  j["holds"] = m.holds;
  if (!m.feasible) {
    j["objective"] = nullptr;
    return j;
  }
  j["objective"] = m.objective;
  j["own_objective"] = m.own_objective;
  if (m.checked_from > 0.0) {
    j["tighter_design_checked"] = {{"limit", m.checked_from},
                                   {"feasible", m.checked_feasible},
                                   {"objective", m.checked_objective}};
  }
  j["carried_from_limit"] =
      m.carried_from > 0.0 ? nlohmann::json(m.carried_from) : nlohmann::json();
  nlohmann::json x;
  for (int i = 0; i < kNumDesignVariables; ++i) x[design_variable_name(i)] = m.point[i];
  j["design"] = x;
  j["force_refs"] = m.force_refs;
  // How `evaluation` was made (studies/tradeoffs.h TradeoffMode::evaluation): one force_ref,
  // or each speed's force_ref given to the relay without a schedule.
  j["threshold"] = adaptive ? "per_speed" : "fixed";
  j["violation"] = m.evaluation.violation;
  j["mean_absorbed"] = m.evaluation.mean_absorbed;
  nlohmann::json speeds = nlohmann::json::array();
  for (const SpeedEvaluation& e : m.evaluation.speeds) {
    speeds.push_back({{"speed", e.speed},
                      {"force_ref", e.force_ref},
                      {"feasible", e.feasible},
                      {"absorbed_fraction", figure_json(e.figures.absorbed_fraction)},
                      {"margin_stroke", e.margin_stroke},
                      {"margin_deceleration", e.margin_deceleration},
                      {"margin_pressure", e.margin_pressure},
                      {"margin_switches", e.margin_switches}});
  }
  j["speeds"] = speeds;
  return j;
}

// What re-evaluating a point's designs needs beside their design files (whose device tables
// hold the controller's sample_period, delay and dwell): the impacts, the limits and
// tolerances of the point's problem, its uncertain parameters and its working set of cases.
nlohmann::json working_set_json(const DesignProblem& p) {
  nlohmann::json cases = nlohmann::json::array();
  for (const UncertainCase& c : p.cases) cases.push_back(case_json(p, c));
  nlohmann::json j = problem_limits_json(p);
  j["controller"] = {{"sample_period", p.base.controller.sample_period},
                     {"delay", p.base.controller.delay},
                     {"min_dwell", p.base.controller.min_dwell}};
  j["uncertainty"] = uncertainty_json(p);
  j["cases"] = cases;
  return j;
}

}  // namespace

nlohmann::json to_json(const TradeoffResult& r) {
  nlohmann::json j;
  j["format"] = "paa-tradeoffs/1";
  j["provenance"] = provenance_json(r.input, r.seed);
  j["units"] = "SI: m, m/s^2, Pa, m^3, m^2, N";
  j["problem"] = r.source;
  j["seed"] = r.seed;
  j["wall_time_s"] = r.wall_time;
  nlohmann::json points = nlohmann::json::array();
  for (const TradeoffPoint& pt : r.points) {
    nlohmann::json p;
    p["axis"] = kTradeoffAxisNames.name(pt.axis);
    p["limit"] = pt.limit;
    p["infeasible"] = pt.infeasible;
    p["fixed"] = mode_json(pt.fixed, false);
    p["adaptive"] = mode_json(pt.adaptive, true);
    if (pt.infeasible.empty()) p["working_set"] = working_set_json(pt.problem);
    p["wall_time_s"] = pt.wall_time;
    points.push_back(p);
  }
  j["points"] = points;
  return j;
}

namespace {

bool deceleration(const TradeoffPoint& p) { return p.axis == TradeoffAxis::kDeceleration; }

std::string limit_text(const TradeoffPoint& p) {
  return deceleration(p) ? table_number(p.limit / kStandardGravity) + " g"
                         : table_number(p.limit * 1e3) + " mm";
}

std::string design_file(const TradeoffPoint& p, const char* mode) {
  return deceleration(p)
             ? fmt::format("designs/deceleration_{:.4g}g_{}.toml", p.limit / kStandardGravity, mode)
             : fmt::format("designs/stroke_{:.4g}mm_{}.toml", p.limit * 1e3, mode);
}

// The design as a config `paa simulate` runs: the impact at the top speed, the adaptive
// design with its schedule (as paa optimize writes design_adaptive.toml).
std::string design_toml(const TradeoffPoint& p, const TradeoffMode& m, bool adaptive,
                        unsigned long seed) {
  DesignPoint x = m.point;
  if (adaptive) x[kVarForceRef] = m.force_refs.back();
  Config c = design_config(p.problem, x, p.problem.speeds.back());
  c.note =
      fmt::format("paa tradeoffs: {} design of {} at {} = {} (seed {})",
                  adaptive ? "adaptive" : "fixed-threshold", p.problem.source,
                  deceleration(p) ? "deceleration_limit" : "stroke_limit", limit_text(p), seed);
  if (adaptive) {
    c.controller.schedule_speed = p.problem.speeds;
    c.controller.schedule_force_ref = m.force_refs;
  }
  return to_toml(c);
}

std::string objective_cell(const TradeoffPoint& p, const TradeoffMode& m) {
  if (!m.optimised) return "infeasible limit";
  if (!m.feasible) return "no feasible design";
  std::string cell =
      fmt::format("{:.4f}{}", m.objective, m.holds ? "" : " (worst case breaks a limit)");
  if (m.carried_from > 0.0) {
    TradeoffPoint from = p;
    from.limit = m.carried_from;
    cell += fmt::format(" (the {} design; this limit's own optimisation reached {:.4f})",
                        limit_text(from), m.own_objective);
  }
  return cell;
}

// A looser limit admits every design a tighter one does (the same worst cases, a larger
// margin), so its optimum is at least the tighter one's: an objective below the best of a
// tighter limit of the same axis is the optimiser's reach, not physics, and is said so.
std::string reach_note(const TradeoffResult& r, const TradeoffPoint& p, bool adaptive) {
  const TradeoffMode& m = adaptive ? p.adaptive : p.fixed;
  if (!m.holds) return "";
  const TradeoffPoint* best = nullptr;
  for (const TradeoffPoint& q : r.points) {
    const TradeoffMode& n = adaptive ? q.adaptive : q.fixed;
    if (q.axis != p.axis || !(q.limit < p.limit) || !n.holds) continue;
    if (best == nullptr || n.objective > (adaptive ? best->adaptive : best->fixed).objective)
      best = &q;
  }
  if (best == nullptr) return "";
  const double b = (adaptive ? best->adaptive : best->fixed).objective;
  // 1e-6: far above the figures' rounding, far below a difference a designer acts on.
  if (!(m.objective < b - 1e-6)) return "";
  // The tighter design was evaluated on this point's problem (carry_tighter_designs): a looser
  // limit admits it, but this point's working set of worst cases is its own.
  if (m.checked_from > 0.0) {
    TradeoffPoint from = p;
    from.limit = m.checked_from;
    if (!m.checked_feasible)
      return fmt::format(
          " (below {:.4f} at the tighter {}, whose design breaks a limit on this point's worst "
          "cases: the two robust searches found different worst cases)",
          b, limit_text(*best));
    return fmt::format(
        " (below {:.4f} at the tighter {}, whose design reaches {:.4f} on this point's worst "
        "cases: the two robust searches found different worst cases)",
        b, limit_text(*best), m.checked_objective);
  }
  return fmt::format(
      " (below {:.4f} at the tighter {}, whose design keeps this limit too: "
      "the optimiser's reach)",
      b, limit_text(*best));
}

std::string plot_cell(const TradeoffMode& m) {
  return m.feasible ? format_number(m.objective) : "";  // gnuplot: a missing point
}

}  // namespace

void write_tradeoffs(const TradeoffResult& r, const std::string& dir, bool plots,
                     const std::string& command) {
  const auto file = [&dir](const std::string& name) {
    return (std::filesystem::path(dir) / name).string();
  };
  std::vector<std::string> header = {"axis",
                                     "deceleration_limit [m/s^2]",
                                     "stroke_limit [m]",
                                     "mode",
                                     "feasible [-]",
                                     "holds [-]",
                                     "objective [-]"};
  for (int i = 0; i < kNumDesignVariables; ++i)
    header.push_back(fmt::format("{} [{}]", design_variable_name(i), design_variable_unit(i)));
  header.push_back("design_file");
  header.push_back("infeasible_reason");
  CsvTable csv(header);
  // The plots' data, in the plots' units (g, mm: the axis they are drawn on).
  CsvTable dec({"deceleration_limit [g]", "fixed_objective [-]", "adaptive_objective [-]"});
  CsvTable str({"stroke_limit [mm]", "fixed_objective [-]", "adaptive_objective [-]"});
  std::string md = "# What each limit buys (paa tradeoffs)\n\n";
  md += provenance_text(provenance_json(r.input, r.seed)) + "\n\n";
  md += fmt::format(
      "Written by `{}`. Problem: {}; seed {}; {} s. Each point is the problem with one limit "
      "replaced, optimised as `paa optimize` optimises it (nominal round, then robust rounds "
      "over its [uncertainty]); objective: the worst-case smallest absorbed fraction over the "
      "speeds and the uncertain parameters. \"worst case breaks a limit\": the optimiser's best "
      "keeps the limits on its working set but not at every fast-path worst case. A looser limit "
      "admits every design of a tighter one: where the tighter limit's design, evaluated on the "
      "looser problem, beats the looser limit's own optimum, it is that limit's design (the cell "
      "says so and what the own optimisation reached). Each feasible "
      "point's design is a file `paa simulate` runs.\n\n",
      command, r.source, r.seed, table_number(r.wall_time));
  MarkdownTable md_dec({"deceleration limit", "fixed", "adaptive", "adaptive - fixed",
                        "fixed design file", "adaptive design file"});
  MarkdownTable md_str({"stroke limit", "fixed", "adaptive", "adaptive - fixed",
                        "fixed design file", "adaptive design file"});
  make_directories(file("designs"));
  for (const TradeoffPoint& p : r.points) {
    std::string files[2];
    int k = 0;
    for (const auto& [m, name] : {std::pair<const TradeoffMode*, const char*>{&p.fixed, "fixed"},
                                  {&p.adaptive, "adaptive"}}) {
      std::vector<std::string> row = {deceleration(p) ? "deceleration_limit" : "stroke_limit",
                                      format_number(p.problem.deceleration_limit),
                                      format_number(p.problem.stroke_limit),
                                      name,
                                      m->feasible ? "1" : "0",
                                      m->holds ? "1" : "0",
                                      m->feasible ? format_number(m->objective) : ""};
      for (int i = 0; i < kNumDesignVariables; ++i)
        row.push_back(m->feasible ? format_number(m->point[i]) : "");
      if (m->feasible) {
        files[k] = design_file(p, name);
        write_file_atomic(file(files[k]), design_toml(p, *m, k == 1, r.seed));
      }
      row.push_back(files[k]);
      row.push_back(p.infeasible.empty() ? "" : p.infeasible.front());
      csv.add_row(row);
      ++k;
    }
    const std::string gain = p.fixed.feasible && p.adaptive.feasible
                                 ? fmt::format("{:+.4f}", p.adaptive.objective - p.fixed.objective)
                                 : "";
    const std::vector<std::string> md_row = {
        limit_text(p),
        p.infeasible.empty() ? objective_cell(p, p.fixed) + reach_note(r, p, false)
                             : "infeasible: " + p.infeasible.front(),
        objective_cell(p, p.adaptive) + reach_note(r, p, true),
        gain,
        files[0].empty() ? "" : "`" + files[0] + "`",
        files[1].empty() ? "" : "`" + files[1] + "`"};
    if (deceleration(p)) {
      md_dec.add_row(md_row);
      dec.add_row(
          {format_number(p.limit / kStandardGravity), plot_cell(p.fixed), plot_cell(p.adaptive)});
    } else {
      md_str.add_row(md_row);
      str.add_row({format_number(p.limit * 1e3), plot_cell(p.fixed), plot_cell(p.adaptive)});
    }
  }
  write_file_atomic(file("tradeoffs.csv"), csv.str());
  write_file_atomic(file("tradeoffs.json"), json_text(to_json(r)));
  write_file_atomic(file("tradeoffs_deceleration.csv"), dec.str());
  write_file_atomic(file("tradeoffs_stroke.csv"), str.str());
  md += "## Against the deceleration limit\n\n" + md_dec.str() + "\n";
  md += "## Against the stroke limit\n\n" + md_str.str() + "\n";
  if (plots) {
    std::string err;
    const auto curves = [](const std::string& file) {
      return std::vector<Curve>{
          {file, "1", "2", "fixed threshold", 1.0, 1.0, "linespoints", "pt 7"},
          {file, "1", "3", "adaptive threshold", 1.0, 1.0, "linespoints", "pt 5"}};
    };
    const PlotStyle style(900, 600, "outside right top", 1.5, /*x_tight=*/false);
    if (!plot_lines(dir, "tradeoffs_deceleration",
                    "Best worst-case absorbed fraction against the deceleration limit",
                    "deceleration limit [g]", "worst-case absorbed fraction [-]",
                    curves("tradeoffs_deceleration.csv"), &err, style))
      md += "\nPlot failed: " + err + "\n";
    if (!plot_lines(dir, "tradeoffs_stroke",
                    "Best worst-case absorbed fraction against the stroke limit",
                    "stroke limit [mm]", "worst-case absorbed fraction [-]",
                    curves("tradeoffs_stroke.csv"), &err, style))
      md += "\nPlot failed: " + err + "\n";
    md +=
        "\nPlots: tradeoffs_deceleration.png, tradeoffs_stroke.png (a missing point: no "
        "feasible design).\n";
  }
  write_file_atomic(file("tradeoffs.md"), md);
}

}  // namespace paa
