// tradeoffs_command.cpp: `paa tradeoffs [PROBLEM.toml]` (studies/tradeoffs.h): flags -> spec,
// run, write, exit code; and write_tradeoffs, the report of a TradeoffResult.
#include "studies/tradeoffs_command.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "core/text.h"
#include "studies/cli_checks.h"
#include "studies/commands.h"
#include "studies/io.h"
#include "studies/output_folder.h"
#include "studies/plots.h"
#include "studies/summary.h"

namespace paa {

namespace {

bool deceleration(const TradeoffPoint& p) { return p.axis == TradeoffAxis::kDeceleration; }

std::string limit_text(const TradeoffPoint& p) {
  return deceleration(p) ? fmt::format("{:.4g} g", p.limit / kStandardGravity)
                         : fmt::format("{:.4g} mm", p.limit * 1e3);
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

std::string objective_cell(const TradeoffMode& m) {
  if (!m.optimised) return "infeasible limit";
  if (!m.feasible) return "no feasible design";
  return fmt::format("{:.4f}{}", m.objective, m.holds ? "" : " (worst case breaks a limit)");
}

std::string plot_cell(const TradeoffMode& m) {
  return m.feasible ? format_number(m.objective) : "";  // gnuplot: a missing point
}

}  // namespace

void write_tradeoffs(OutputFolder& folder, const TradeoffResult& r, bool plots,
                     const std::string& command) {
  std::vector<std::string> header = {
      "axis",         "deceleration_limit [m/s^2]", "stroke_limit [m]", "mode", "feasible", "holds",
      "objective [-]"};
  for (int i = 0; i < kNumDesignVariables; ++i)
    header.push_back(fmt::format("{} [{}]", design_variable_name(i), design_variable_unit(i)));
  header.push_back("design_file");
  header.push_back("infeasible_reason");
  CsvTable csv(header);
  CsvTable dec({"deceleration_limit [g]", "fixed", "adaptive"});
  CsvTable str({"stroke_limit [mm]", "fixed", "adaptive"});
  std::string md = "# What each limit buys (paa tradeoffs)\n\n";
  md += fmt::format(
      "Written by `{}`. Problem: {}; seed {}; {:.1f} s. Each point is the problem with one limit "
      "replaced, optimised as `paa optimize` optimises it (nominal round, then robust rounds "
      "over its [uncertainty]); objective: the worst-case smallest absorbed fraction over the "
      "speeds and the uncertain parameters. \"worst case breaks a limit\": the optimiser's best "
      "keeps the limits on its working set but not at every fast-path worst case. Each feasible "
      "point's design is a file `paa simulate` runs.\n\n",
      command, r.source, r.seed, r.wall_time);
  MarkdownTable md_dec({"deceleration limit", "fixed", "adaptive", "adaptive - fixed",
                        "fixed design file", "adaptive design file"});
  MarkdownTable md_str({"stroke limit", "fixed", "adaptive", "adaptive - fixed",
                        "fixed design file", "adaptive design file"});
  make_directories(folder.path("designs"));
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
        folder.write(files[k], design_toml(p, *m, k == 1, r.seed));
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
        p.infeasible.empty() ? objective_cell(p.fixed) : "infeasible: " + p.infeasible.front(),
        objective_cell(p.adaptive),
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
  folder.write("tradeoffs.csv", csv.str());
  folder.write("tradeoffs.json", json_text(to_json(r)));
  folder.write("tradeoffs_deceleration.csv", dec.str());
  folder.write("tradeoffs_stroke.csv", str.str());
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
    if (!plot_lines(folder.staging(), "tradeoffs_deceleration",
                    "Best worst-case absorbed fraction against the deceleration limit",
                    "deceleration limit [g]", "worst-case absorbed fraction [-]",
                    curves("tradeoffs_deceleration.csv"), &err, style))
      md += "\nPlot failed: " + err + "\n";
    if (!plot_lines(folder.staging(), "tradeoffs_stroke",
                    "Best worst-case absorbed fraction against the stroke limit",
                    "stroke limit [mm]", "worst-case absorbed fraction [-]",
                    curves("tradeoffs_stroke.csv"), &err, style))
      md += "\nPlot failed: " + err + "\n";
    md +=
        "\nPlots: tradeoffs_deceleration.png, tradeoffs_stroke.png (a missing point: no "
        "feasible design).\n";
  }
  folder.write("tradeoffs.md", md);
}

void register_tradeoffs(CLI::App& app) {
  struct Args {
    std::string problem_path;
    std::string out = "out/tradeoffs";
    std::string deceleration = "10:25:6";
    std::string stroke = "50:90:5";
    unsigned long seed = 1;
    long evaluations = 3000, adaptive_evaluations = 300;
    unsigned threads = 0;
    int robust_rounds = 2;
    bool plots = true;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "tradeoffs",
      "what each limit buys: the best fixed and adaptive designs against the deceleration limit "
      "and against the stroke limit (issue 12)");
  cmd->add_option("problem", a->problem_path,
                  "problem file (TOML, as paa optimize); default: "
                  "built-in");
  cmd->add_option("--out", a->out, "output folder")->capture_default_str();
  cmd->add_option("--deceleration-limits", a->deceleration,
                  "START:STOP:COUNT in g (9.80665 m/s^2), at the problem's stroke limit")
      ->capture_default_str();
  cmd->add_option("--stroke-limits", a->stroke,
                  "START:STOP:COUNT in mm, at the problem's deceleration limit")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "seed of the stochastic stages (printed)")
      ->check(seed_check())
      ->capture_default_str();
  cmd->add_option("--evaluations", a->evaluations, "as paa optimize --evaluations")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  cmd->add_option("--adaptive-evaluations", a->adaptive_evaluations,
                  "as paa optimize --adaptive-evaluations")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  cmd->add_option("--robust-rounds", a->robust_rounds, "as paa optimize --robust-rounds")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "worker threads (default: all cores)")
      ->check(threads_check());
  cmd->add_flag("--no-plots{false}", a->plots, "skip the PNG plots");
  cmd->callback([a]() {
    TradeoffSpec spec;
    spec.problem =
        a->problem_path.empty() ? default_design_problem() : load_design_problem(a->problem_path);
    spec.deceleration_limits =
        parse_limit_range(a->deceleration, "--deceleration-limits", kStandardGravity);
    spec.stroke_limits = parse_limit_range(a->stroke, "--stroke-limits", 1e-3);
    const double stroke = spec.problem.base.device.geometry.stroke;
    if (spec.stroke_limits.back() > stroke) {
      throw InputError("--stroke-limits " + a->stroke,
                       fmt::format("every stroke limit must be <= [device] stroke = {} mm",
                                   format_number(stroke * 1e3)));
    }
    // paa optimize's stages (studies/optimize_command.cpp).
    spec.fixed.seed = a->seed;
    spec.fixed.global_evaluations = a->evaluations;
    spec.fixed.local_evaluations = std::max<long>(1, a->evaluations / 5);
    spec.adaptive = spec.fixed;
    spec.adaptive.global_evaluations = a->adaptive_evaluations;
    spec.adaptive.local_evaluations = std::max<long>(1, a->adaptive_evaluations / 3);
    spec.threads = a->threads;
    spec.robust_rounds = a->robust_rounds;
    std::string command = "paa tradeoffs";
    if (!a->problem_path.empty()) command += " " + a->problem_path;
    command += " --deceleration-limits " + a->deceleration + " --stroke-limits " + a->stroke +
               " --seed " + std::to_string(a->seed) + " --out " + a->out;
    OutputFolder folder(a->out, "tradeoffs");  // locked before the work, written at the end
    std::cerr << fmt::format("paa tradeoffs: {}, seed {}, {} points\n", spec.problem.source,
                             a->seed, spec.deceleration_limits.size() + spec.stroke_limits.size());
    const TradeoffResult r =
        run_tradeoffs(spec, [](const std::string& line) { std::cerr << "  " << line << "\n"; });
    write_tradeoffs(folder, r, a->plots, command);
    folder.commit();
    std::cout << "paa tradeoffs: wrote " << a->out
              << "/tradeoffs.md, tradeoffs.csv, tradeoffs.json, designs/"
              << (a->plots ? ", tradeoffs_deceleration.png, tradeoffs_stroke.png" : "") << "\n";
    bool any = false;
    for (const TradeoffPoint& p : r.points) any = any || p.fixed.feasible || p.adaptive.feasible;
    if (!any) command_exit_code() = exit_code(ExitCode::kNegative);
  });
}

}  // namespace paa
