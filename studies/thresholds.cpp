#include "studies/thresholds.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/parallel.h"
#include "core/parameters.h"
#include "core/scenario.h"
#include "core/simulate.h"
#include "core/text.h"
#include "studies/cli_checks.h"
#include "studies/io.h"
#include "studies/output_folder.h"
#include "studies/plots.h"
#include "studies/work_estimate.h"

namespace paa {

namespace {

struct Trial {
  bool feasible = false;
  double objective = std::numeric_limits<double>::infinity();  // [m/s^2] peak deceleration
  SimulationResult result;
};

Trial run(const Config& base, double force_ref, double hysteresis, const ThresholdSearch& s) {
  Config c = base;
  c.controller.force_ref = force_ref;
  c.controller.hysteresis = hysteresis;
  Trial t;
  SimulationOptions o;
  o.settings.rtol = s.rtol;
  t.result = simulate(make_scenario(c), o);
  const ImpactFigures& f = t.result.impact_figures;
  // Only a stop of the body defines the figures (core/figures.h).
  t.feasible = stopped_the_body(t.result.outcome) && *f.stroke_used <= s.stroke_limit;
  if (t.feasible) t.objective = *f.peak_deceleration;
  return t;
}

}  // namespace

ThresholdCell find_threshold(const Config& base_in, double mass, double speed,
                             const ThresholdSearch& s) {
  Config base = base_in;
  if (base.drive.kind != DriveKind::kImpact) {
    throw InputError("thresholds: [test] drive must be \"impact\"");
  }
  base.drive.impact.mass = mass;
  base.drive.impact.speed = speed;
  ThresholdCell cell;
  cell.mass = mass;
  cell.speed = speed;
  double best = std::numeric_limits<double>::infinity();
  Trial best_trial;
  auto consider = [&](double f, double h, Trial&& t) {
    ++cell.simulations;
    if (t.objective < best) {
      best = t.objective;
      cell.force_ref = f;
      cell.hysteresis = h;
      best_trial = std::move(t);
    }
  };
  for (double h : s.hysteresis) {
    // Dense scan.
    const int n = s.force_points;
    std::vector<double> obj(n);
    const double df = (s.force_max - s.force_min) / (n - 1);
    int arg = -1;
    for (int i = 0; i < n; ++i) {
      const double f = s.force_min + df * i;
      Trial t = run(base, f, h, s);
      obj[i] = t.objective;
      if (arg < 0 || obj[i] < obj[arg]) arg = i;
      consider(f, h, std::move(t));
    }
    if (!std::isfinite(obj[arg])) continue;
    // Golden-section refinement on the bracket of the best scan point's neighbours.
    double a = s.force_min + df * std::max(arg - 1, 0);
    double b = s.force_min + df * std::min(arg + 1, n - 1);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    auto eval = [&](double f) {
      Trial t = run(base, f, h, s);
      const double v = t.objective;
      consider(f, h, std::move(t));
      return v;
    };
    double f1 = eval(x1), f2 = eval(x2);
    // Capped: each step shrinks the bracket by 0.618, so kMaxRefineSteps (100) reach a factor
    // 1e-21, far below any tolerance the study file may set; a tolerance below the floating
    // point spacing of the forces can then not make the loop endless.
    for (int step = 0; b - a > s.refine_tolerance && step < kMaxRefineSteps; ++step) {
      if (f1 <= f2) {
        b = x2, x2 = x1, f2 = f1;
        x1 = b - g * (b - a);
        f1 = eval(x1);
      } else {
        a = x1, x1 = x2, f1 = f2;
        x2 = a + g * (b - a);
        f2 = eval(x2);
      }
    }
    if (h == s.hysteresis.front() || obj[arg] < cell.scan_best_deceleration) {
      cell.scan_best_force = s.force_min + df * arg;
      cell.scan_best_deceleration = obj[arg];
    }
  }
  if (std::isfinite(best)) {
    const ImpactFigures& f = best_trial.result.impact_figures;
    cell.feasible = true;
    cell.peak_deceleration = *f.peak_deceleration;  // feasible: a stop, every figure defined
    cell.stroke_used = *f.stroke_used;
    cell.peak_force = *f.peak_force;
    cell.absorbed_fraction = *f.absorbed_fraction;
    cell.rebound_speed = *f.rebound_speed;
    cell.valve_switches = best_trial.result.valve_switches;
  }
  return cell;
}

void register_thresholds(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "thresholds", "Optimal relay force_ref (and hysteresis) per body mass and impact speed");
  auto study = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out/thresholds");
  auto threads = std::make_shared<int>(0);
  cmd->add_option("study", *study, "study TOML file ([thresholds] and config tables)")->required();
  cmd->add_option("--out", *out, "output folder")->capture_default_str();
  auto force = std::make_shared<bool>(false);
  cmd->add_option("--threads", *threads, "worker threads (default: all cores)")
      ->check(threads_check());
  cmd->add_flag("--force", *force, "start a table estimated to run longer than 30 min");
  cmd->callback([=] {
    const StudyFile file = read_study(*study, {"thresholds"});
    const toml::table* tt = file.study["thresholds"].as_table();
    if (!tt) throw InputError(file.path + ": [thresholds]: missing table");
    TomlTable t(file.path, "thresholds", tt);
    t.allow({"masses", "speeds", "stroke_limit", "hysteresis", "force_ref", "refine_tolerance",
             "rtol"});
    if (file.config.drive.kind != DriveKind::kImpact) {
      throw InputError(file.path + ": [test] drive: must be \"impact\" for paa thresholds");
    }
    std::vector<std::string> warnings = file.config.warnings;
    // Every listed value inside the physical range of its config key (core/parameters.h).
    auto check_list = [&](const TomlTable& table, const std::string& key, const char* parameter,
                          const std::vector<double>& values) {
      for (size_t i = 0; i < values.size(); ++i) {
        if (std::string rule = check_parameter_value(parameter, values[i], &warnings);
            !rule.empty()) {
          table.fail(key,
                     fmt::format("{}= {}: {}", values.size() > 1 ? fmt::format("[{}] ", i) : "",
                                 format_number(values[i]), rule));
        }
      }
    };
    const std::vector<double> masses = t.numbers("masses"), speeds = t.numbers("speeds");
    check_list(t, "masses", "test.mass", masses);
    check_list(t, "speeds", "test.speed", speeds);
    if (static_cast<double>(masses.size()) * static_cast<double>(speeds.size()) > 1e6) {
      t.fail("masses", "masses x speeds is more than 1e6 cells");
    }
    ThresholdSearch s;
    const double stroke = file.config.device.geometry.stroke;
    s.stroke_limit = t.number_or("stroke_limit", stroke);
    if (!(s.stroke_limit > 0 && s.stroke_limit <= stroke)) {
      t.fail("stroke_limit", fmt::format("must be in (0, stroke = {}]", stroke));
    }
    s.hysteresis = t.has("hysteresis") ? t.numbers("hysteresis")
                                       : std::vector<double>{file.config.controller.hysteresis};
    for (double h : s.hysteresis) {
      if (!(h > 0)) t.fail("hysteresis", "every hysteresis must be > 0 (ideal relay)");
    }
    check_list(t, "hysteresis", "controller.hysteresis", s.hysteresis);
    if (const toml::table* f = t.subtable("force_ref").table()) {
      TomlTable ft(file.path, "thresholds.force_ref", f);
      ft.allow({"min", "max", "points"});
      s.force_min = ft.number("min");
      s.force_max = ft.number("max");
      s.force_points = static_cast<int>(ft.integer_or("points", 126, 3, 100000));
      if (!(s.force_min >= 0)) ft.fail("min", "must be >= 0");
      if (!(s.force_max > s.force_min)) ft.fail("max", "must be > min");
      check_list(ft, "min", "controller.force_ref", {s.force_min});
      check_list(ft, "max", "controller.force_ref", {s.force_max});
    } else {
      t.fail("force_ref", "missing: { min = .., max = .., points = .. } [N]");
    }
    s.refine_tolerance = t.number_or("refine_tolerance", 0.5);
    // 1e-6 N: far below any force a stand measures, and 1e10 times the floating-point spacing of
    // forces of some 1000 N (a smaller tolerance could never be reached).
    if (!(s.refine_tolerance >= 1e-6 && s.refine_tolerance <= s.force_max - s.force_min)) {
      t.fail_value("refine_tolerance", format_number(s.refine_tolerance),
                   fmt::format("must be in [1e-6, force_ref max - min = {}] N",
                               format_number(s.force_max - s.force_min)));
    }
    s.rtol = t.number_or("rtol", 1e-8);
    if (!(s.rtol >= 1e-13 && s.rtol <= 1e-3)) t.fail("rtol", "must be in [1e-13, 1e-3]");
    for (const std::string& w : warnings)
      std::fprintf(stderr, "paa thresholds: warning: %s\n", w.c_str());

    // Size before work: scan + golden-section steps per cell and hysteresis.
    const double df = (s.force_max - s.force_min) / (s.force_points - 1);
    const double refine_steps =
        std::min<double>(kMaxRefineSteps,
                         std::max(0.0, std::log(2 * df / s.refine_tolerance) / std::log(1.618))) +
        2;
    SimulationOptions probe;
    probe.settings.rtol = s.rtol;
    const int n_threads = *threads > 0 ? *threads : default_threads();
    check_work("paa thresholds",
               static_cast<double>(masses.size() * speeds.size() * s.hysteresis.size()) *
                   (s.force_points + refine_steps),
               time_one_simulation(file.config, probe), n_threads, *force);
    OutputFolder folder(*out, "thresholds");

    std::vector<ThresholdCell> cells(masses.size() * speeds.size());
    Progress progress("paa thresholds", static_cast<long>(cells.size()));
    parallel_for(static_cast<long>(cells.size()), *threads, [&](long k) {
      cells[k] =
          find_threshold(file.config, masses[k / speeds.size()], speeds[k % speeds.size()], s);
      progress.advance();
    });
    progress.finish();

    CsvTable csv({"mass", "speed", "impact_energy", "ideal_force", "status", "force_ref",
                  "hysteresis", "peak_deceleration", "stroke_used", "peak_force",
                  "absorbed_fraction", "rebound_speed", "valve_switches", "scan_force_ref",
                  "scan_peak_deceleration", "simulations"});
    MarkdownTable md({"M [kg]", "v0 [m/s]", "E [J]", "F_ideal [N]", "force_ref [N]", "dF [N]",
                      "peak decel [m/s^2]", "stroke used [mm]", "absorbed [-]"});
    long sims = 0;
    for (const ThresholdCell& c : cells) {
      const double energy = 0.5 * c.mass * c.speed * c.speed;
      const double ideal = energy / s.stroke_limit;
      sims += c.simulations;
      if (c.feasible) {
        csv.add_row({format_number(c.mass), format_number(c.speed), format_number(energy),
                     format_number(ideal), "ok", format_number(c.force_ref),
                     format_number(c.hysteresis), format_number(c.peak_deceleration),
                     format_number(c.stroke_used), format_number(c.peak_force),
                     format_number(c.absorbed_fraction), format_number(c.rebound_speed),
                     std::to_string(c.valve_switches), format_number(c.scan_best_force),
                     format_number(c.scan_best_deceleration), std::to_string(c.simulations)});
        md.add_row({format_number(c.mass), format_number(c.speed), fmt::format("{:.2f}", energy),
                    fmt::format("{:.1f}", ideal), fmt::format("{:.1f}", c.force_ref),
                    fmt::format("{:g}", c.hysteresis), fmt::format("{:.1f}", c.peak_deceleration),
                    fmt::format("{:.2f}", 1e3 * c.stroke_used),
                    fmt::format("{:.3f}", c.absorbed_fraction)});
      } else {
        csv.add_row({format_number(c.mass), format_number(c.speed), format_number(energy),
                     format_number(ideal), "infeasible: no force_ref in the scan stops the body",
                     "", "", "", "", "", "", "", "", "", "", std::to_string(c.simulations)});
        md.add_row({format_number(c.mass), format_number(c.speed), fmt::format("{:.2f}", energy),
                    fmt::format("{:.1f}", ideal), "infeasible", "", "", "", ""});
      }
    }
    folder.write("thresholds.csv", csv.str());
    std::string hyst;
    for (double h : s.hysteresis) hyst += (hyst.empty() ? "" : ", ") + format_number(h);
    std::string text = fmt::format(
        "# Optimal relay thresholds\n\nStudy `{}`. For each body mass M and impact speed v0: the "
        "force_ref and hysteresis dF (candidates {} N) with the lowest peak deceleration among "
        "the runs that stop the body without bottoming out and with stroke_used <= {} m. "
        "Method: the peak deceleration is a non-smooth (sawtooth-like) function of force_ref, so "
        "force_ref is scanned densely ({} values in [{}, {}] N) and the best scan point refined "
        "by golden-section search on its neighbours' bracket down to {} N. F_ideal = M v0^2 / "
        "(2 stroke_limit) is the constant force that stops the body exactly at the limit. "
        "Ties go to the lowest force_ref: where the table shows 0 N, every force_ref below the "
        "gas preload gives the same run (the valve opens at contact and stays open). "
        "Fast integrator, rtol {}; {} simulations in all.\n\n",
        *study, hyst, format_number(s.stroke_limit), s.force_points, format_number(s.force_min),
        format_number(s.force_max), format_number(s.refine_tolerance), format_number(s.rtol), sims);
    text += md.str();
    if (!warnings.empty()) {
      text += "\nWarnings (implausible values of the study file):\n\n";
      for (const std::string& w : warnings) text += "- " + w + "\n";
    }
    // Plot: force_ref against the impact energy, with the ideal line.
    CsvTable line({"energy", "ideal_force"});
    double emax = 0;
    for (const ThresholdCell& c : cells) emax = std::max(emax, 0.5 * c.mass * c.speed * c.speed);
    for (int i = 0; i <= 50; ++i) {
      const double e = emax * i / 50.0;
      line.add_row({format_number(e), format_number(e / s.stroke_limit)});
    }
    folder.write("ideal_force.csv", line.str());
    std::string error;
    Curve optimal;
    optimal.data_file = "thresholds.csv";
    optimal.x = "impact_energy";
    optimal.y = "force_ref";
    optimal.legend = "optimal force_ref";
    optimal.style = "points";
    optimal.options = "pt 7 ps 1.2";
    Curve ideal_line;
    ideal_line.data_file = "ideal_force.csv";
    ideal_line.x = "energy";
    ideal_line.y = "ideal_force";
    ideal_line.legend = "ideal M v0^2 / (2 stroke_limit)";
    PlotStyle style;
    style.key = "top left";
    if (plot_lines(folder.staging(), "force_ref_vs_energy",
                   "Optimal force_ref against impact energy", "impact energy 1/2 M v0^2 [J]",
                   "force [N]", {optimal, ideal_line}, &error, style)) {
      text += "\n![force_ref against impact energy](force_ref_vs_energy.png)\n";
    } else {
      text += "\n(plot not drawn: " + error + ")\n";
    }
    folder.write("thresholds.md", text);
    folder.commit();
    std::printf("paa thresholds: %zu cells, %ld simulations; %s/thresholds.csv, thresholds.md\n",
                cells.size(), sims, out->c_str());
  });
}

}  // namespace paa
