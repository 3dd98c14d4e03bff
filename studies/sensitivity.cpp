#include "studies/sensitivity.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "core/parallel.h"
#include "core/parameters.h"
#include "core/scenario.h"
#include "core/simulate.h"
#include "core/text.h"
#include "core/timer.h"
#include "optim/forward_sensitivity.h"
#include "optim/global_sensitivity.h"
#include "studies/cli_checks.h"
#include "studies/io.h"
#include "studies/output_folder.h"
#include "studies/plots.h"
#include "studies/study_file.h"
#include "studies/summary.h"
#include "studies/work_estimate.h"

namespace paa {

namespace {

constexpr SensitivityParameter kAllParameters[] = {
    SensitivityParameter::kVolumeC0,        SensitivityParameter::kVolumeD0,
    SensitivityParameter::kInitialPressure, SensitivityParameter::kValveArea,
    SensitivityParameter::kDischarge,       SensitivityParameter::kFriction,
    SensitivityParameter::kHeatTransfer,    SensitivityParameter::kForceRef,
    SensitivityParameter::kHysteresis};

// A figure of a run; std::nullopt where core/figures.h leaves it undefined.
using FigureFn = std::function<std::optional<double>(const SimulationResult&)>;

struct LocalEntry {
  bool ok = false;                   // all three runs succeeded
  double value = 0;                  // d ln y / d ln p (central)
  double forward = 0, backward = 0;  // one-sided, normalised
  bool smooth = true;
  std::string note;
};

// Central difference of figure `fig` in parameter p (relative step h), normalised.
LocalEntry local_fd(const Scenario& base, SensitivityParameter p, const FigureFn& fig, double h,
                    const SimulationOptions& opt, const SimulationResult& r0) {
  LocalEntry e;
  const double p0 = parameter_value(base, p);
  const SimulationResult rp = simulate(with_parameter(base, p, p0 * (1 + h)), opt);
  const SimulationResult rm = simulate(with_parameter(base, p, p0 * (1 - h)), opt);
  if (!rp.ok() || !rm.ok() || !r0.ok()) {
    e.note = "simulation failed: " + (rp.ok() ? rm.message : rp.message);
    return e;
  }
  const std::optional<double> f0 = fig(r0), fp = fig(rp), fm = fig(rm);
  if (!f0 || !fp || !fm) {
    e.note = std::string("figure undefined (outcome ") +
             outcome_name((!f0   ? r0
                           : !fp ? rp
                                 : rm)
                              .outcome) +
             ")";
    return e;
  }
  const double y0 = *f0, yp = *fp, ym = *fm;
  if (y0 == 0) {
    e.note = "figure is 0 at the design point (no logarithmic sensitivity)";
    return e;
  }
  e.ok = true;
  e.value = (yp - ym) / (2 * h) / y0;
  e.forward = (yp - y0) / h / y0;
  e.backward = (y0 - ym) / h / y0;
  const bool same_switches =
      rp.valve_switches == r0.valve_switches && rm.valve_switches == r0.valve_switches;
  const double scale = std::max({std::abs(e.forward), std::abs(e.backward), 1e-6});
  const bool agree = std::abs(e.forward - e.backward) <= 0.1 * scale;
  e.smooth = same_switches && agree;
  if (!same_switches) {
    e.note = fmt::format("non-smooth: valve switches {} / {} / {} at p(1-h), p, p(1+h)",
                         rm.valve_switches, r0.valve_switches, rp.valve_switches);
  } else if (!agree) {
    e.note = fmt::format("non-smooth: one-sided differences {:.4g} and {:.4g} differ", e.backward,
                         e.forward);
  }
  return e;
}

std::string cell(double v) { return fmt::format("{:.4g}", v); }

// A gnuplot clustered bar chart; columns of `dat`: label, then (value, low, high) per series.
bool bar_chart(const std::string& dir, const std::string& name, const std::string& title,
               const std::string& ylabel, const std::vector<std::string>& series,
               const std::string& dat, std::string* error) {
  write_file_atomic(dir + "/" + name + ".dat", dat);
  std::string plot = "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    plot += fmt::format("{}'{}.dat' using {}:{}:{}{} title {}", i ? ", " : "", name, 2 + 3 * i,
                        3 + 3 * i, 4 + 3 * i, i == 0 ? ":xtic(1)" : "", gnuplot_quote(series[i]));
  }
  const std::string script = fmt::format(
      "{}\nset title {}\nset ylabel {}\nset style data histograms\n"
      "set style histogram errorbars gap 2 lw 1\nset style fill solid 0.7 border -1\n"
      "set boxwidth 0.9\nset xtics rotate by -30 noenhanced\nset grid ytics\nset yrange [0:*]\n"
      "set key top right\n{}\n",
      gnuplot_png_terminal(900, 600), gnuplot_quote(title), gnuplot_quote(ylabel), plot);
  return run_gnuplot(dir, name, script, error);
}

}  // namespace

void register_sensitivity(CLI::App& app) {
  auto* cmd = app.add_subcommand("sensitivity",
                                 "Local (CVODES / finite differences) and global (Morris, Sobol) "
                                 "sensitivity tables of a design point");
  auto study = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out/sensitivity");
  auto threads = std::make_shared<int>(0);
  cmd->add_option("study", *study, "study TOML file ([sensitivity] and config tables)")->required();
  cmd->add_option("--out", *out, "output folder")->capture_default_str();
  auto force = std::make_shared<bool>(false);
  cmd->add_option("--threads", *threads, "worker threads (default: all cores)")
      ->check(threads_check());
  cmd->add_flag("--force", *force, "start a study estimated to run longer than 30 min");
  cmd->callback([=] {
    const StudyFile file = read_study(*study, {"sensitivity"});
    const toml::table* st = file.study["sensitivity"].as_table();
    if (!st) throw InputError(file.path + ": [sensitivity]: missing table");
    if (file.config.drive.kind != DriveKind::kImpact) {
      throw InputError(file.path + ": [test] drive: must be \"impact\" (the design point)");
    }
    TomlTable t(file.path, "sensitivity", st);
    t.allow({"rtol", "relative_step", "kinematic", "global"});
    const double rtol = t.number_or("rtol", 1e-10);
    if (!(rtol >= 1e-13 && rtol <= 1e-4)) t.fail("rtol", "must be in [1e-13, 1e-4]");
    const double h = t.number_or("relative_step", 1e-3);
    if (!(h > 0 && h <= 0.1)) t.fail("relative_step", "must be in (0, 0.1]");
    TomlTable kt(file.path, "sensitivity.kinematic", t.subtable("kinematic").table());
    kt.allow({"amplitude", "frequency", "cycles"});
    SineDrive sine;
    sine.amplitude = kt.number_or("amplitude", 0.04);
    sine.frequency = kt.number_or("frequency", 1.0);
    sine.cycles = static_cast<int>(kt.integer_or("cycles", 2, 1, 1000));
    if (!(sine.amplitude > 0 && 2 * sine.amplitude <= file.config.device.geometry.stroke)) {
      kt.fail("amplitude", "must be > 0 with 2 amplitude <= stroke");
    }
    if (!(sine.frequency > 0)) kt.fail("frequency", "must be > 0");
    std::vector<std::string> warnings = file.config.warnings;
    if (std::string rule = check_parameter_value("test.amplitude", sine.amplitude, &warnings);
        !rule.empty()) {
      kt.fail_value("amplitude", format_number(sine.amplitude), rule);
    }
    if (std::string rule = check_parameter_value("test.frequency", sine.frequency, &warnings);
        !rule.empty()) {
      kt.fail_value("frequency", format_number(sine.frequency), rule);
    }

    // [sensitivity.global], read and checked whole before any work (nothing is computed or
    // written for a study whose global table is wrong).
    struct Range {
      std::string name;
      double min, max;
    };
    bool global = false;
    MorrisOptions mo;
    SaltelliOptions so;
    double grtol = 1e-8;
    std::vector<Range> ranges;
    if (const toml::table* gt = t.subtable("global").table()) {
      global = true;
      TomlTable g(file.path, "sensitivity.global", gt);
      g.allow({"seed", "rtol", "morris_trajectories", "morris_levels", "sobol_samples", "bootstrap",
               "parameter"});
      const uint64_t seed = static_cast<uint64_t>(g.integer_or("seed", 1, 0, INT64_MAX));
      grtol = g.number_or("rtol", 1e-8);
      if (!(grtol >= 1e-13 && grtol <= 1e-3)) g.fail("rtol", "must be in [1e-13, 1e-3]");
      mo.trajectories = static_cast<int>(g.integer_or("morris_trajectories", 20, 2, 100000));
      mo.levels = static_cast<int>(g.integer_or("morris_levels", 4, 2, 100));
      if (mo.levels % 2) g.fail("morris_levels", "must be even");
      mo.seed = seed;
      so.base_samples = static_cast<int>(g.integer_or("sobol_samples", 256, 2, 100'000'000));
      so.bootstrap = static_cast<int>(g.integer_or("bootstrap", 200, 0, 100000));
      so.seed = seed + 1;
      const toml::array* pa = g.array_of_tables("parameter");
      if (!pa || pa->empty()) g.fail("parameter", "missing: [[sensitivity.global.parameter]]");
      for (size_t i = 0; i < pa->size(); ++i) {
        TomlTable p(file.path, fmt::format("sensitivity.global.parameter #{}", i + 1),
                    pa->get(i)->as_table());
        p.allow({"name", "min", "max"});
        Range r{p.string_or("name", ""), p.number("min"), p.number("max")};
        if (r.name.empty()) p.fail("name", "missing (required key)");
        if (!(r.max > r.min)) p.fail("max", "must be > min");
        for (double v : {r.min, r.max}) {
          Config c = file.config;
          try {
            set_parameter(&c, r.name, v);
          } catch (const InputError& e) {
            p.fail("name", e.what());
          }
          if (std::string rule = check_parameter_value(r.name, v, &warnings); !rule.empty()) {
            p.fail_value(v == r.min ? "min" : "max", format_number(v), rule);
          }
          if (std::string b = check_config(c); !b.empty()) {
            p.fail("min/max",
                   fmt::format("{} = {} breaks a config rule: {}", r.name, format_number(v), b));
          }
        }
        ranges.push_back(r);
      }
      // The designs are held in memory: N (k + 2) rows of k numbers.
      const double k = static_cast<double>(ranges.size());
      const double runs = mo.trajectories * (k + 1) + so.base_samples * (k + 2);
      if (runs > 1e8) {
        g.fail("sobol_samples", fmt::format("{} Morris and Sobol runs: at most 1e8 (the designs "
                                            "are kept in memory)",
                                            runs));
      }
    }
    for (const std::string& w : warnings)
      std::fprintf(stderr, "paa sensitivity: warning: %s\n", w.c_str());
    {
      // Size before work: the local differences (about 3 x 9 x 3 runs at rtol) and the global
      // designs at their rtol (work_estimate.h).
      SimulationOptions probe;
      probe.settings.rtol = rtol;
      const int n_threads = *threads > 0 ? *threads : default_threads();
      const double local_runs = 3.0 * 9 * 3 + 30;
      double global_runs = 0;
      if (global) {
        const double k = static_cast<double>(ranges.size());
        global_runs = mo.trajectories * (k + 1) + so.base_samples * (k + 2);
      }
      check_work("paa sensitivity", local_runs + global_runs,
                 time_one_simulation(file.config, probe), n_threads, *force);
    }
    OutputFolder folder(*out, "sensitivity");
    const std::string out_dir = folder.staging();

    const Scenario base = make_scenario(file.config);
    SimulationOptions opt;
    opt.settings.rtol = rtol;
    std::string page = fmt::format(
        "# Sensitivity tables\n\nStudy `{}`. Design point: the study file's device; impact M = "
        "{} kg, v0 = {} m/s, force_ref = {} N, hysteresis = {} N, p_init = {} Pa.\n\n",
        *study, format_number(base.drive.impact.mass), format_number(base.drive.impact.speed),
        format_number(base.controller.force_ref), format_number(base.controller.hysteresis),
        format_number(base.initial.pressure_C));

    // ---- Local, impact: central differences.
    const std::vector<std::pair<std::string, FigureFn>> impact_figs = {
        {"stroke_used", [](const SimulationResult& r) { return r.impact_figures.stroke_used; }},
        {"peak_deceleration",
         [](const SimulationResult& r) { return r.impact_figures.peak_deceleration; }},
        {"absorbed_fraction",
         [](const SimulationResult& r) { return r.impact_figures.absorbed_fraction; }}};
    const SimulationResult r0 = simulate(base, opt);
    if (!r0.ok()) {
      throw InputError(file.path + ": the design point fails to simulate: " + r0.message);
    }
    CsvTable csv({"test", "figure", "parameter", "value", "d_ln_y_d_ln_p", "method", "smooth",
                  "forward", "backward", "note"});
    MarkdownTable local_md({"parameter", "stroke_used", "peak_deceleration", "absorbed_fraction"});
    std::vector<std::string> notes;
    const int np = static_cast<int>(std::size(kAllParameters));
    std::vector<std::vector<LocalEntry>> entries(np, std::vector<LocalEntry>(impact_figs.size()));
    parallel_for(np * static_cast<long>(impact_figs.size()), *threads, [&](long k) {
      entries[k / impact_figs.size()][k % impact_figs.size()] =
          local_fd(base, kAllParameters[k / impact_figs.size()],
                   impact_figs[k % impact_figs.size()].second, h, opt, r0);
    });
    for (int i = 0; i < np; ++i) {
      const SensitivityParameter p = kAllParameters[i];
      std::vector<std::string> row = {sensitivity_parameter_name(p)};
      for (size_t f = 0; f < impact_figs.size(); ++f) {
        const LocalEntry& e = entries[i][f];
        csv.add_row({"impact", impact_figs[f].first, sensitivity_parameter_name(p),
                     format_number(parameter_value(base, p)), e.ok ? format_number(e.value) : "",
                     "central FD", e.smooth ? "yes" : "no", e.ok ? format_number(e.forward) : "",
                     e.ok ? format_number(e.backward) : "", e.note});
        std::string c = e.ok ? cell(e.value) : "n/a";
        if (!e.smooth || !e.ok) {
          notes.push_back(fmt::format("{} / {}: {}", sensitivity_parameter_name(p),
                                      impact_figs[f].first, e.note));
          c += " (*)";
        }
        row.push_back(c);
      }
      local_md.add_row(row);
    }
    page += fmt::format(
        "## Local, impact: d ln y / d ln p\n\nMethod: central finite differences of simulate() "
        "(fast path, rtol {}), relative step h = {} (noise ~1e-9/h, truncation O(h^2)). The "
        "design point has {} valve switches: the relay makes these figures piecewise smooth, "
        "CVODES forward sensitivities across its switches would need a sensitivity-aware event "
        "loop (jump conditions at each switch), which the kernel does not have. (*) = "
        "non-smooth here (listed below). valve_area and discharge_coefficient enter the model "
        "only as their product C_d A_v (eq 20), hence equal rows.\n\n",
        format_number(rtol), format_number(h), r0.valve_switches);
    page += local_md.str() + "\n";
    for (auto& n : notes) page += "- " + n + "\n";
    if (!notes.empty()) page += "\n";

    // ---- Local, kinematic sine with the valve held open: CVODES vs FD.
    Scenario kin = base;
    kin.drive = DriveSpec{};
    kin.drive.kind = DriveKind::kSine;
    kin.drive.sine = sine;
    Scenario kin_open = kin;
    kin_open.valve_replay = ValveSchedule{{0.0}, {1}};
    const KinematicSensitivity ks = kinematic_sensitivity(kin_open, true, rtol);
    MarkdownTable kin_md({"parameter", "CVODES forward", "central FD", "relative difference"});
    std::string kin_text;
    if (!ks.ok) {
      kin_text = "CVODES forward sensitivity failed: " + ks.message + "\n\n";
    } else {
      const int nc = static_cast<int>(ks.energy_per_cycle.size());
      double e_mean = 0;
      for (double e : ks.energy_per_cycle) e_mean += e / nc;
      auto mean_energy = [](const SimulationResult& r) -> std::optional<double> {
        const std::vector<double>& e = r.kinematic_figures.energy_per_cycle;
        if (e.empty()) return std::nullopt;
        double s = 0;
        for (double v : e) s += v;
        return s / e.size();
      };
      SimulationOptions kopt = opt;
      kopt.integrator = IntegratorKind::kCvode;
      const SimulationResult k0 = simulate(kin_open, kopt);
      for (int j = 0; j < kNumSmoothParameters; ++j) {
        const auto p = static_cast<SensitivityParameter>(j);
        double d = 0;
        for (int c = 0; c < nc; ++c) d += ks.d_energy[c][j] / nc;
        const double cv = d * ks.parameter_values[j] / e_mean;
        const LocalEntry fd = local_fd(kin_open, p, mean_energy, h, kopt, k0);
        const double rel =
            fd.ok ? std::abs(cv - fd.value) / std::max(std::abs(fd.value), 1e-12) : 0;
        kin_md.add_row({sensitivity_parameter_name(p), cell(cv), fd.ok ? cell(fd.value) : "n/a",
                        fd.ok ? fmt::format("{:.1e}", rel) : fd.note});
        csv.add_row({"sine_valve_open", "energy_per_cycle_mean", sensitivity_parameter_name(p),
                     format_number(parameter_value(kin_open, p)), format_number(cv),
                     "CVODES forward", "yes", "", "", ""});
        if (fd.ok) {
          csv.add_row({"sine_valve_open", "energy_per_cycle_mean", sensitivity_parameter_name(p),
                       format_number(parameter_value(kin_open, p)), format_number(fd.value),
                       "central FD", fd.smooth ? "yes" : "no", format_number(fd.forward),
                       format_number(fd.backward), fd.note});
        }
      }
      kin_text = fmt::format(
          "Mean energy per cycle {} J over {} cycles; CVODES {} steps. force_ref and hysteresis "
          "do not act (no relay).\n\n",
          cell(e_mean), nc, ks.steps);
    }
    page += fmt::format(
        "## Local, kinematic sine with the valve held open: energy per cycle\n\nSine a = {} m, f "
        "= {} Hz, {} cycles, valve open throughout (smooth: no switching). CVODES forward "
        "sensitivities (staggered, rtol {}) against central differences of simulate() (CVODE "
        "path, same rtol, h = {}).\n\n",
        format_number(sine.amplitude), format_number(sine.frequency), sine.cycles,
        format_number(rtol), format_number(h));
    page += kin_text + kin_md.str() + "\n";

    // ---- Local, kinematic sine with the relay: FD.
    {
      auto mean_energy = [](const SimulationResult& r) -> std::optional<double> {
        const std::vector<double>& e = r.kinematic_figures.energy_per_cycle;
        if (e.empty()) return std::nullopt;
        double s = 0;
        for (double v : e) s += v;
        return s / e.size();
      };
      const SimulationResult k0 = simulate(kin, opt);
      MarkdownTable md({"parameter", "d ln E / d ln p", "smooth"});
      std::vector<LocalEntry> es(np);
      parallel_for(np, *threads, [&](long i) {
        es[i] = local_fd(kin, kAllParameters[i], mean_energy, h, opt, k0);
      });
      for (int i = 0; i < np; ++i) {
        const LocalEntry& e = es[i];
        const auto p = kAllParameters[i];
        md.add_row({sensitivity_parameter_name(p), e.ok ? cell(e.value) : "n/a",
                    e.smooth ? "yes" : e.note});
        csv.add_row({"sine_relay", "energy_per_cycle_mean", sensitivity_parameter_name(p),
                     format_number(parameter_value(kin, p)), e.ok ? format_number(e.value) : "",
                     "central FD", e.smooth ? "yes" : "no", e.ok ? format_number(e.forward) : "",
                     e.ok ? format_number(e.backward) : "", e.note});
      }
      page += fmt::format(
          "## Local, kinematic sine with the relay: energy per cycle\n\nSame sine, relay "
          "force_ref = {} N, dF = {} N ({} valve switches): central differences of "
          "simulate() (fast path, rtol {}, h = {}).\n\n",
          format_number(kin.controller.force_ref), format_number(kin.controller.hysteresis),
          k0.valve_switches, format_number(rtol), format_number(h));
      page += md.str() + "\n";
    }
    write_file_atomic(out_dir + "/local.csv", csv.str());

    // ---- Global.
    if (global) {
      const int k = static_cast<int>(ranges.size());
      SimulationOptions gopt;
      gopt.settings.rtol = grtol;
      // failures: per figure, the runs that failed or leave it undefined (core/figures.h: a
      // bottomed-out impact has a stroke but no peak deceleration or absorbed fraction).
      auto evaluate = [&](const UnitDesign& d, std::vector<std::vector<double>>* y,
                          std::vector<long>* failures) {
        y->assign(impact_figs.size(), std::vector<double>(d.size(), 0.0));
        std::vector<std::vector<char>> failed(impact_figs.size(), std::vector<char>(d.size(), 0));
        Progress progress("paa sensitivity (global)", static_cast<long>(d.size()));
        parallel_for(static_cast<long>(d.size()), *threads, [&](long i) {
          Config c = file.config;
          for (int j = 0; j < k; ++j) {
            set_parameter(&c, ranges[j].name,
                          ranges[j].min + (ranges[j].max - ranges[j].min) * d[i][j]);
          }
          const SimulationResult r = simulate(make_scenario(c), gopt);
          for (size_t f = 0; f < impact_figs.size(); ++f) {
            const std::optional<double> v = impact_figs[f].second(r);
            failed[f][i] = !r.ok() || !v;
            (*y)[f][i] = v.value_or(0.0);
          }
          progress.advance();
        });
        progress.finish();
        failures->assign(impact_figs.size(), 0);
        for (size_t f = 0; f < impact_figs.size(); ++f)
          for (char x : failed[f]) (*failures)[f] += x;
      };
      std::printf("paa sensitivity: global seed %llu (Morris), %llu (Saltelli)\n",
                  static_cast<unsigned long long>(mo.seed),
                  static_cast<unsigned long long>(so.seed));
      const UnitDesign md_design = morris_design(k, mo);
      const UnitDesign sd_design = saltelli_design(k, so);
      std::vector<std::vector<double>> ym, ys;
      std::vector<long> fail_m, fail_s;
      evaluate(md_design, &ym, &fail_m);
      evaluate(sd_design, &ys, &fail_s);
      std::string gtext = fmt::format("## Global\n\nParameters and ranges (uniform):\n\n");
      MarkdownTable rt({"parameter", "min", "max"});
      for (auto& r : ranges) rt.add_row({r.name, format_number(r.min), format_number(r.max)});
      gtext +=
          rt.str() +
          fmt::format(
              "\nMorris: {} trajectories, {} levels, seed {} ({} runs). Sobol: Saltelli sampling N "
              "= "
              "{} ({} runs), first order Saltelli 2010, total Jansen, {} bootstrap resamples (95 % "
              "percentile intervals), seed {}. Fast path, rtol {}.\n\n",
              mo.trajectories, mo.levels, mo.seed, md_design.size(), so.base_samples,
              sd_design.size(), so.bootstrap, so.seed, format_number(grtol));
      {
        // Runs whose figure is undefined (core/figures.h) cannot enter the estimators.
        MarkdownTable ft({"figure", "runs without it, Morris", "runs without it, Sobol"});
        for (size_t f = 0; f < impact_figs.size(); ++f)
          ft.add_row({impact_figs[f].first, std::to_string(fail_m[f]), std::to_string(fail_s[f])});
        gtext +=
            "Runs that failed or leave the figure undefined (a bottomed-out impact has its "
            "stroke, = stroke, but no peak deceleration or absorbed fraction); a figure "
            "with any is not estimated:\n\n" +
            ft.str() + "\n";
      }
      CsvTable mcsv({"figure", "parameter", "mu", "mu_star", "sigma"});
      CsvTable scsv({"figure", "parameter", "S1", "S1_low", "S1_high", "ST", "ST_low", "ST_high"});
      for (size_t f = 0; f < impact_figs.size(); ++f) {
        const std::string& fig = impact_figs[f].first;
        gtext += "### " + fig + "\n\n";
        if (fail_m[f] == 0) {
          const MorrisIndices m = morris_indices(md_design, ym[f], k);
          MarkdownTable mt({"parameter", "mu*", "sigma", "mu"});
          std::string dat = "# parameter mu* 0 mu* sigma 0 sigma\n";
          for (int j = 0; j < k; ++j) {
            mt.add_row({ranges[j].name, cell(m.mu_star[j]), cell(m.sigma[j]), cell(m.mu[j])});
            mcsv.add_row({fig, ranges[j].name, format_number(m.mu[j]), format_number(m.mu_star[j]),
                          format_number(m.sigma[j])});
            dat += fmt::format("\"{}\" {} {} {} {} {} {}\n", ranges[j].name, m.mu_star[j],
                               m.mu_star[j], m.mu_star[j], m.sigma[j], m.sigma[j], m.sigma[j]);
          }
          gtext +=
              "Morris elementary effects (per full range of the parameter, figure in SI):"
              "\n\n" +
              mt.str() + "\n";
          std::string err;
          if (bar_chart(out_dir, "morris_" + fig, "Morris: " + fig, fig + " per parameter range",
                        {"mu*", "sigma"}, dat, &err)) {
            gtext += fmt::format("![Morris {}](morris_{}.png)\n\n", fig, fig);
          } else {
            gtext += "(chart not drawn: " + err + ")\n\n";
          }
        } else {
          gtext += "Morris indices not computed: runs without the figure (above).\n\n";
        }
        if (fail_s[f] == 0) {
          const SobolIndices s = sobol_indices(ys[f], k, so);
          MarkdownTable sm({"parameter", "S1", "S1 95 % CI", "ST", "ST 95 % CI"});
          std::string dat = "# parameter S1 low high ST low high\n";
          for (int j = 0; j < k; ++j) {
            sm.add_row({ranges[j].name, cell(s.first[j]),
                        fmt::format("[{:.3g}, {:.3g}]", s.first_low[j], s.first_high[j]),
                        cell(s.total[j]),
                        fmt::format("[{:.3g}, {:.3g}]", s.total_low[j], s.total_high[j])});
            scsv.add_row({fig, ranges[j].name, format_number(s.first[j]),
                          format_number(s.first_low[j]), format_number(s.first_high[j]),
                          format_number(s.total[j]), format_number(s.total_low[j]),
                          format_number(s.total_high[j])});
            dat += fmt::format("\"{}\" {} {} {} {} {} {}\n", ranges[j].name, s.first[j],
                               s.first_low[j], s.first_high[j], s.total[j], s.total_low[j],
                               s.total_high[j]);
          }
          gtext += fmt::format("Sobol indices (output variance {}):\n\n", cell(s.variance)) +
                   sm.str() + "\n";
          std::string err;
          if (bar_chart(out_dir, "sobol_" + fig, "Sobol indices: " + fig, "index [-]",
                        {"first order S1", "total ST"}, dat, &err)) {
            gtext += fmt::format("![Sobol {}](sobol_{}.png)\n\n", fig, fig);
          } else {
            gtext += "(chart not drawn: " + err + ")\n\n";
          }
        } else {
          gtext += "Sobol indices not computed: runs without the figure (above).\n\n";
        }
      }
      write_file_atomic(out_dir + "/global_morris.csv", mcsv.str());
      write_file_atomic(out_dir + "/global_sobol.csv", scsv.str());
      write_file_atomic(out_dir + "/global.md", gtext);
      page += gtext;
    }
    if (!warnings.empty()) {
      page += "## Warnings\n\nImplausible values of the study file:\n\n";
      for (const std::string& w : warnings) page += "- " + w + "\n";
    }
    write_file_atomic(out_dir + "/local.md", page.substr(0, page.find("## Global")));
    write_file_atomic(out_dir + "/sensitivity.md", page);
    folder.commit();
    std::printf("paa sensitivity: %s/sensitivity.md, local.csv%s\n", out->c_str(),
                t.has("global") ? ", global_morris.csv, global_sobol.csv" : "");
  });
}

}  // namespace paa
