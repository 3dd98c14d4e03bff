#include "studies/paper.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>

#include "app/commands.h"
#include "core/text.h"
#include "core/timer.h"
#include "studies/cli_checks.h"
#include "studies/io.h"
#include "studies/output_folder.h"
#include "studies/plots.h"
#include "studies/summary.h"

namespace paa {

namespace {

constexpr int kCycles = 2;           // [-] cycles per test (the paper shows a few; 2 suffice)
constexpr double kAmplitude = 0.04;  // [m] Figures 9-12
constexpr double kHysteresis = 10;   // [N] dF, assumed (MODEL.md 5: the paper gives none)

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string sci(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", digits, v);
  return buf;
}

// The duration of a test's drive [s].
double drive_duration(const PaperTest& t) { return t.cycles / t.frequency(); }

}  // namespace

double PaperTest::frequency() const {
  // MODEL.md 7: sine z = a (1 - cos 2 pi f t) peaks at zdot = 2 pi f a: f = v / (2 pi a).
  if (drive == DriveKind::kSine) return speed / (2.0 * M_PI * amplitude);
  return speed / (4.0 * amplitude);  // triangle 0 -> 2a -> 0 at speed v: period 4 a / v
}

std::vector<PaperTest> paper_tests() {
  std::vector<PaperTest> tests;
  auto base = [](std::string name, int figure, DriveKind drive, double speed, double p_init,
                 double force_ref) {
    PaperTest t;
    t.name = std::move(name);
    t.figure = figure;
    t.drive = drive;
    t.amplitude = kAmplitude;
    t.speed = speed;
    t.cycles = kCycles;
    t.p_init = p_init;
    t.force_ref = force_ref;
    t.hysteresis = kHysteresis;
    t.gas_model = GasModel::kEnergy;
    t.model_label = "energy";
    return t;
  };
  // Figure 9: sine 0.5 m/s, p_init 0.5 MPa, CTRL 300 N; energy vs constant-polytropic.
  const double kappa_prime = Device{}.gas.kappa_energy();
  tests.push_back(base("fig9_energy", 9, DriveKind::kSine, 0.5, 0.5e6, 300));
  {
    PaperTest t = base("fig9_polytropic_n1", 9, DriveKind::kSine, 0.5, 0.5e6, 300);
    t.gas_model = GasModel::kPolytropic;
    t.polytropic_exponent = 1.0;
    t.model_label = "polytropic n=1";
    tests.push_back(t);
  }
  {
    PaperTest t = base("fig9_polytropic_kappa", 9, DriveKind::kSine, 0.5, 0.5e6, 300);
    t.gas_model = GasModel::kPolytropic;
    t.polytropic_exponent = kappa_prime;
    t.model_label = "polytropic n=" + fixed(kappa_prime, 5);
    tests.push_back(t);
  }
  // Figure 10: sine at 0.25 and 0.5 m/s, energy model. Assumption: p_init 0.5 MPa and
  // CTRL 300 N as in Figure 9 (fig10_sine_v0.50 is the scenario of fig9_energy).
  tests.push_back(base("fig10_sine_v0.25", 10, DriveKind::kSine, 0.25, 0.5e6, 300));
  tests.push_back(base("fig10_sine_v0.50", 10, DriveKind::kSine, 0.5, 0.5e6, 300));
  // Figures 11 and 12: triangle at 0.25 m/s, p_init 0.3 / 0.5 MPa, CTRL 100 to 500 N.
  for (int figure : {11, 12}) {
    const double p_init = figure == 11 ? 0.3e6 : 0.5e6;
    for (int ctrl : {100, 200, 300, 400, 500}) {
      tests.push_back(base("fig" + std::to_string(figure) + "_ctrl" + std::to_string(ctrl), figure,
                           DriveKind::kTriangle, 0.25, p_init, ctrl));
    }
  }
  return tests;
}

Scenario paper_scenario(const PaperTest& t) {
  Scenario s;  // default device (MODEL.md 1), no effects, ideal relay
  s.controller.force_ref = t.force_ref;
  s.controller.hysteresis = t.hysteresis;
  s.controller.sample_period = 0.0;
  s.controller.delay = 0.0;
  // Both chambers at p_init (absolute, MODEL.md 1) and the ambient temperature.
  s.initial = {t.p_init, t.p_init, s.device.ambient.temperature, s.device.ambient.temperature};
  s.drive.kind = t.drive;
  if (t.drive == DriveKind::kSine) {
    s.drive.sine = {t.amplitude, t.frequency(), t.cycles};
  } else {
    s.drive.triangle = {t.amplitude, t.speed, t.cycles};
  }
  s.options.gas_model = t.gas_model;
  if (t.gas_model == GasModel::kPolytropic) s.options.polytropic_exponent = t.polytropic_exponent;
  return s;
}

SimulationResult run_paper_test(const PaperTest& test, IntegratorKind integrator, double rtol,
                                Trajectory* trajectory, long points) {
  SimulationOptions o;
  o.integrator = integrator;
  o.settings.rtol = rtol;
  if (trajectory && points > 0) o.output_interval = drive_duration(test) / points;
  return simulate(paper_scenario(test), o, trajectory);
}

std::vector<std::pair<std::string, double>> paper_figures(const SimulationResult& r) {
  std::vector<std::pair<std::string, double>> f;
  for (const auto& [name, value] : figure_columns(r)) {
    if (name == "steps" || name == "rhs_evaluations" || name == "energy_per_cycle_mean") continue;
    if (value) f.emplace_back(name, *value);  // an undefined figure (a failed run) is left out
  }
  return f;
}

double max_relative_difference(const SimulationResult& a, const SimulationResult& b,
                               std::string* worst_figure) {
  const auto fa = paper_figures(a), fb = paper_figures(b);
  if (!a.ok() || !b.ok() || fa.size() != fb.size()) return std::numeric_limits<double>::infinity();
  double worst = -1.0;
  for (size_t i = 0; i < fa.size(); ++i) {
    const double ref = std::abs(fb[i].second);
    const double diff = std::abs(fa[i].second - fb[i].second);
    const double rel = ref > 0.0 ? diff / ref : (diff > 0.0 ? 1.0 : 0.0);
    if (rel > worst) {
      worst = rel;
      if (worst_figure) *worst_figure = fa[i].first;
    }
  }
  worst = std::max(worst, 0.0);
  return worst;
}

namespace {

struct TestOutcome {
  PaperTest test;
  SimulationResult fast, cvode;
  double fast_time = 0, cvode_time = 0;  // [s] wall time
  double max_rel = 0;                    // [-] fast vs CVODE
  std::string worst_figure;
};

nlohmann::json test_json(const TestOutcome& o, bool cross_check) {
  const PaperTest& t = o.test;
  nlohmann::json j;
  j["name"] = t.name;
  j["figure"] = t.figure;
  j["drive"] = drive_name(t.drive);
  j["amplitude"] = t.amplitude;
  j["speed"] = t.speed;
  j["frequency"] = t.frequency();
  j["cycles"] = t.cycles;
  j["p_init"] = t.p_init;
  j["force_ref"] = t.force_ref;
  j["hysteresis"] = t.hysteresis;
  j["gas_model"] = t.gas_model == GasModel::kPolytropic ? "polytropic" : "energy";
  if (t.gas_model == GasModel::kPolytropic) j["polytropic_exponent"] = t.polytropic_exponent;
  j["model"] = t.model_label;
  j["csv"] = t.name + ".csv";
  j["fast"] = summary_json(o.fast);
  j["fast"]["run_time_s"] = o.fast_time;
  if (cross_check) {
    j["cvode"] = summary_json(o.cvode);
    j["cvode"]["run_time_s"] = o.cvode_time;
    if (std::isfinite(o.max_rel)) {
      j["max_relative_difference_fast_vs_cvode"] = o.max_rel;
      j["worst_figure"] = o.worst_figure;
    } else {
      j["max_relative_difference_fast_vs_cvode"] = nullptr;  // a run failed: see statuses
    }
  }
  return j;
}

// Overlay plots of one figure: F_e against t, F_e against z, p_C and p_D against t.
void figure_plots(const std::string& dir, int figure, const std::vector<TestOutcome>& outcomes,
                  std::vector<std::string>* errors) {
  std::vector<Curve> time, loops, pressures;
  std::string what;
  for (const TestOutcome& o : outcomes) {
    const PaperTest& t = o.test;
    if (t.figure != figure || !o.fast.ok()) continue;
    std::string legend;
    if (figure == 9) legend = t.model_label;
    if (figure == 10)
      legend = "v = " + fixed(t.speed, 2) + " m/s, f = " + fixed(t.frequency(), 3) + " Hz";
    if (figure >= 11) legend = "CTRL " + fixed(t.force_ref, 0) + " N";
    const std::string csv = t.name + ".csv";
    namespace c = timeseries_column;
    time.push_back({csv, c::kTime, c::kForce, legend, 1.0, 1.0});
    loops.push_back({csv, c::kDisplacement, c::kForce, legend, 1e3, 1.0});
    // One colour per test; p_C solid, p_D dashed.
    const std::string colour = "lc " + std::to_string(time.size());
    time.back().options = colour;
    loops.back().options = colour;
    pressures.push_back(
        {csv, c::kTime, c::kPressureC, "p_C, " + legend, 1.0, 1e-6, "lines", colour});
    pressures.push_back(
        {csv, c::kTime, c::kPressureD, "p_D, " + legend, 1.0, 1e-6, "lines", colour + " dt 2"});
    what = figure <= 10
               ? "sine, a = 0.04 m, p_init " + fixed(t.p_init * 1e-6, 1) + " MPa, CTRL " +
                     fixed(t.force_ref, 0) + " N"
               : "triangle 0.25 m/s, a = 0.04 m, p_init " + fixed(t.p_init * 1e-6, 1) + " MPa";
  }
  if (time.empty()) return;
  if (figure == 9) what = "energy vs constant-polytropic, sine 0.5 m/s, p_init 0.5 MPa, CTRL 300 N";
  const std::string head = "Figure " + std::to_string(figure) + ": " + what;
  PlotStyle key_outside;  // many curves: the key beside the plot
  key_outside.key = "outside right top";
  PlotStyle key_inside;  // the key under the plot, clear of the curves
  key_inside.key = "below";
  const std::string f = "fig" + std::to_string(figure);
  std::string e;
  if (!plot_lines(dir, f + "_time", head, "t [s]", "F_e [N]", time, &e, key_inside))
    errors->push_back(e);
  if (!plot_lines(dir, f + "_loops", head, "z [mm]", "F_e [N]", loops, &e, key_inside))
    errors->push_back(e);
  if (!plot_lines(dir, f + "_pressures", head, "t [s]", "p [MPa, absolute]", pressures, &e,
                  key_outside))
    errors->push_back(e);
}

}  // namespace

std::vector<PaperStatement> paper_statements() {
  // Only what /work/shared/MODEL.md (sections 1, 5-7) says the paper states; the paper's
  // plotted (measured and modelled) values are not in the project's sources.
  const double f_slow = PaperTest{.speed = 0.25}.frequency();
  const double f_fast = PaperTest{.speed = 0.5}.frequency();
  const Device d;
  return {
      {"9, 10", "sine drive",
       "amplitude 0.04 m at 10 Hz and 20 Hz, speeds 0-0.25 m/s and 0-0.5 m/s",
       "amplitude 0.04 m, peak speed 0.25 and 0.5 m/s, f = " + table_number(f_slow) + " and " +
           table_number(f_fast) + " Hz",
       "a sine of amplitude a and frequency f peaks at 2 pi f a: 0.04 m at 20 Hz would be "
       "5 m/s; amplitude and speed kept, f = v / (2 pi a) (MODEL.md 7)"},
      {"9", "gas models",
       "energy model (polytropic coefficient recalculated every step) against a "
       "constant-polytropic one",
       "energy model against constant-polytropic n = 1 and n = 1 + R/c_v = " +
           table_number(d.gas.kappa_energy()),
       "the paper's constant n is not in MODEL.md: both limits are run (MODEL.md 2)"},
      {"11, 12", "initial pressure", "p_init 0.3 MPa and 0.5 MPa (gauge or absolute not said)",
       "0.3 MPa (Figure 11) and 0.5 MPa (Figure 12), absolute, both chambers, T_a = 292 K",
       "read as absolute (MODEL.md 1)"},
      {"11, 12", "controller", "relay on the gas force, CTRL 100 N to 500 N, no hysteresis given",
       "CTRL 100, 200, 300, 400, 500 N; ideal relay, dF = " + table_number(kHysteresis) + " N",
       "dF is not in the paper: assumed (MODEL.md 5)"},
      {"all", "device", "Table 1 (bore, areas, volumes, 100 mm stroke, alpha, gas properties)",
       "Table 1 as given, stroke " + table_number(d.geometry.stroke * 1e3) + " mm",
       "the same values (MODEL.md 1); Table 1's R differs from c_p - c_v by 0.8 J/(kg K)"},
      {"all", "valve area, friction", "not given",
       "A_v = " + table_number(d.valve_area) + " m^2 (C_d " +
           table_number(d.discharge_coefficient) + "), f_f = " + table_number(d.friction) + " N",
       "assumed (MODEL.md 1, 7)"},
      {"9-12", "measured and modelled curves", "plotted in the paper's figures",
       "the figures in the table above",
       "the paper's plotted values are not in the project's "
       "sources (MODEL.md gives none): no numeric comparison with its curves is made"},
  };
}

namespace {

std::string energy_list(const SimulationResult& r) {
  std::string s;
  for (size_t i = 0; i < r.kinematic_figures.energy_per_cycle.size(); ++i)
    s += (i ? " / " : "") + fixed(r.kinematic_figures.energy_per_cycle[i], 3);
  return s;
}

// No input file: the built-in device (MODEL.md 1) and the tests of paper_tests().
Config paper_input() {
  Config input;
  input.source = "<built-in default: the paper's tests>";
  return input;
}

std::string figures_markdown(const std::vector<TestOutcome>& outcomes, const PaperArgs& args,
                             double worst_overall, const std::string& worst_where) {
  std::string md;
  md += "# The paper's experiments (Figures 9 to 12), reproduced\n\n";
  md += provenance_text(provenance_json(paper_input())) + "\n\n";
  md += "Generated by `paa paper --out " + args.out_dir +
        "` (studies/paper.cpp); do not edit. "
        "SI units unless stated; pressures are absolute.\n\n";
  md += "Every test: " + std::to_string(kCycles) +
        " cycles, amplitude 0.04 m, dF = 10 N, ideal relay (no sample period, no delay), the "
        "default device of MODEL.md 1. Figures from the fast path (DOPRI5) at rtol " +
        format_number(args.rtol) +
        ". Plots: figN_time.png (F_e against t), figN_loops.png "
        "(force-displacement loops), figN_pressures.png (p_C, p_D against t); one CSV per "
        "test (NAME.csv, columns of timeseries.csv).\n\n";
  MarkdownTable table({"test", "drive", "p_init [MPa]", "CTRL [N]", "model", "peak force [N]",
                       "min force [N]", "peak p_C [MPa]", "peak p_D [MPa]",
                       "energy per cycle [J] (cycle 1 / 2)", "valve switches", "status"});
  for (const TestOutcome& o : outcomes) {
    const PaperTest& t = o.test;
    const std::string drive =
        t.drive == DriveKind::kSine
            ? "sine " + fixed(t.speed, 2) + " m/s peak, f = " + fixed(t.frequency(), 4) + " Hz"
            : "triangle " + fixed(t.speed, 2) + " m/s, f = " + fixed(t.frequency(), 4) + " Hz";
    const SimulationResult& r = o.fast;
    const KinematicFigures& k = r.kinematic_figures;
    // Undefined figures (a failed run: core/figures.h) are empty cells.
    std::string status = outcome_name(r.outcome);
    if (!r.ok()) status += ": " + r.message;
    table.add_row({t.name, drive, fixed(t.p_init * 1e-6, 1), fixed(t.force_ref, 0), t.model_label,
                   figure_cell(k.peak_force, 1.0, 2), figure_cell(k.min_force, 1.0, 2),
                   figure_cell(k.peak_pressure_C, 1e-6, 4), figure_cell(k.peak_pressure_D, 1e-6, 4),
                   energy_list(r), std::to_string(r.valve_switches), status});
  }
  md += table.str();
  md +=
      "\nfig10_sine_v0.50 is the scenario of fig9_energy (its numbers must be, and are, the "
      "same).\n";

  if (args.cross_check) {
    md += "\n## Cross-check: fast path against CVODE\n\n";
    md += "Each test was re-run on the CVODE path (BDF) at rtol " + format_number(args.rtol) +
          ". Relative difference of each figure above (peak and min force, peak pressures, "
          "energy of each cycle, valve switches) |fast - cvode| / |cvode|; the largest per "
          "test:\n\n";
    MarkdownTable cross({"test", "max rel. difference", "figure", "switches fast / cvode",
                         "steps fast / cvode", "rhs evals fast / cvode", "time fast / cvode [ms]"});
    for (const TestOutcome& o : outcomes) {
      cross.add_row(
          {o.test.name, std::isfinite(o.max_rel) ? sci(o.max_rel, 2) : "failed run", o.worst_figure,
           std::to_string(o.fast.valve_switches) + " / " + std::to_string(o.cvode.valve_switches),
           std::to_string(o.fast.stats.steps) + " / " + std::to_string(o.cvode.stats.steps),
           std::to_string(o.fast.stats.rhs_evaluations) + " / " +
               std::to_string(o.cvode.stats.rhs_evaluations),
           fixed(o.fast_time * 1e3, 2) + " / " + fixed(o.cvode_time * 1e3, 2)});
    }
    md += cross.str();
    md += "\n**Largest relative difference over all tests and figures: " +
          (std::isfinite(worst_overall) ? sci(worst_overall, 2) : std::string("a run failed")) +
          "** (" + worst_where + ").\n";
  }

  const double kappa_prime = Device{}.gas.kappa_energy();
  md += "\n## What the paper states beside what we ran\n\n";
  md +=
      "The project's sources (MODEL.md) give the paper's test conditions, not the values of its "
      "plotted curves: **the paper's plotted values are not in the project's sources, so no "
      "numeric comparison with its curves is made.** What the paper states, what this "
      "reproduction ran, and why they differ:\n\n";
  MarkdownTable stated({"figures", "quantity", "the paper states", "we ran", "why it differs"});
  for (const PaperStatement& p : paper_statements())
    stated.add_row({p.figures, p.quantity, p.paper, p.ours, p.why});
  md += stated.str();
  md += "\n## How MODEL.md section 7 was read\n\n";
  md +=
      "- **Amplitude and speed kept, frequency derived.** Figures 9 and 10 state amplitude "
      "0.04 m at 10 Hz and 20 Hz with speeds up to 0.25 and 0.5 m/s; a sine of amplitude a "
      "and frequency f peaks at 2 pi f a, so 0.04 m at 20 Hz would be 5 m/s. The "
      "reproduction keeps a = 0.04 m and the peak speed v and uses f = v / (2 pi a): " +
      fixed(0.25 / (2 * M_PI * 0.04), 3) + " Hz for 0.25 m/s and " +
      fixed(0.5 / (2 * M_PI * 0.04), 3) +
      " Hz for 0.5 m/s (about 1 and 2 Hz). The sine is z = a (1 - cos 2 pi f t), from 0 to "
      "2a = 0.08 m.\n";
  md +=
      "- **Triangle (Figures 11, 12):** z from 0 to 2a = 0.08 m and back at a constant "
      "0.25 m/s, period 4a/v = 0.64 s.\n";
  md +=
      "- **Assumed device values (not in the paper):** valve flow area A_v = 3.0e-6 m^2 "
      "(C_d = 0.6), Coulomb seal friction f_f = 15 N, relay hysteresis dF = 10 N; the rest "
      "is Table 1 (MODEL.md 1).\n";
  md +=
      "- **Pressures absolute:** p_init = 0.3 and 0.5 MPa are read as absolute pressures in "
      "both chambers at T_a = 292 K (the paper does not say gauge or absolute).\n";
  md +=
      "- **Figure 9 models:** the energy model (MODEL.md 2) against the constant-polytropic "
      "model with n = 1 (isothermal) and n = kappa' = 1 + R/c_v = " +
      fixed(kappa_prime, 5) +
      " (the adiabatic exponent of the energy model; kappa = 1.4 is used only in the valve "
      "law).\n";
  md += "- **Figure 10 setting:** p_init 0.5 MPa and CTRL 300 N are assumed (as Figure 9).\n";
  md += "- **Cycles:** " + std::to_string(kCycles) +
        " cycles per test, starting from rest at z = 0 with the valve closed; the first "
        "cycle includes the start-up transient, hence the two energies per test.\n";
  md += "- Table 1's R differs from c_p - c_v by 0.8 J/(kg K): its values are used as given.\n";
  return md;
}

}  // namespace

int run_paper(const PaperArgs& args) {
  if (!(args.rtol >= 1e-14 && args.rtol <= 1e-2))
    throw std::invalid_argument(
        "--rtol " + fmt::format("{}", args.rtol) +
        ": must be a finite number in [1e-14, 1e-2] (a relative tolerance)");
  if (args.points < 1 || args.points > 1'000'000)
    throw std::invalid_argument("--points " + std::to_string(args.points) +
                                ": must be in [1, 1000000] (samples per test CSV)");
  const std::vector<PaperTest> tests = paper_tests();
  // Locked before any work, written all at once at the end (studies/output_folder.h).
  OutputFolder folder(args.out_dir, "paper");
  const std::string dir = folder.staging();
  std::vector<TestOutcome> outcomes;
  Progress progress("paa paper", static_cast<long>(tests.size()));
  int code = exit_code(ExitCode::kDone);
  for (const PaperTest& t : tests) {
    TestOutcome o;
    o.test = t;
    Trajectory trajectory;
    Stopwatch clock;
    o.fast = run_paper_test(t, IntegratorKind::kFast, args.rtol, &trajectory, args.points);
    o.fast_time = clock.seconds();
    if (o.fast.ok()) {
      write_file_atomic(dir + "/" + t.name + ".csv", timeseries_csv(trajectory));
    } else {
      code = exit_code(ExitCode::kRunFailed);
    }
    if (args.cross_check) {
      clock.restart();
      o.cvode = run_paper_test(t, IntegratorKind::kCvode, args.rtol);
      o.cvode_time = clock.seconds();
      if (!o.cvode.ok()) code = exit_code(ExitCode::kRunFailed);
      o.max_rel = max_relative_difference(o.fast, o.cvode, &o.worst_figure);
    }
    outcomes.push_back(std::move(o));
    progress.advance();
  }
  progress.finish();

  double worst = 0.0;
  std::string worst_where = "-";
  for (const TestOutcome& o : outcomes) {
    if (!args.cross_check) break;
    if (!(o.max_rel <= worst)) {
      worst = o.max_rel;
      worst_where = o.test.name + ", " + o.worst_figure;
    }
  }

  std::vector<std::string> plot_errors;
  if (args.plots) {
    for (int figure : {9, 10, 11, 12}) figure_plots(dir, figure, outcomes, &plot_errors);
  }

  nlohmann::json j;
  j["format"] = "paa-paper/1";
  j["provenance"] = provenance_json(paper_input());
  j["generated_by"] = "paa paper --out " + args.out_dir;
  j["units"] = "SI: m, m/s, Hz, N, Pa (absolute), J, s";
  j["cycles_per_test"] = kCycles;
  j["rtol"] = args.rtol;
  j["figures_from"] = "fast";
  j["device"] = {{"valve_area", Device{}.valve_area},
                 {"discharge_coefficient", Device{}.discharge_coefficient},
                 {"friction", Device{}.friction},
                 {"heat_transfer_coefficient", Device{}.heat_transfer_coefficient}};
  j["paper_states"] = nlohmann::json::array();
  for (const PaperStatement& p : paper_statements())
    j["paper_states"].push_back({{"figures", p.figures},
                                 {"quantity", p.quantity},
                                 {"paper", p.paper},
                                 {"ours", p.ours},
                                 {"why", p.why}});
  j["tests"] = nlohmann::json::array();
  for (const TestOutcome& o : outcomes) j["tests"].push_back(test_json(o, args.cross_check));
  if (args.cross_check) {
    if (std::isfinite(worst)) {
      j["max_relative_difference_fast_vs_cvode"] = worst;
    } else {
      j["max_relative_difference_fast_vs_cvode"] = nullptr;
    }
    j["worst"] = worst_where;
  }
  write_file_atomic(dir + "/figures.json", json_text(j));
  write_file_atomic(dir + "/figures.md", figures_markdown(outcomes, args, worst, worst_where));
  folder.commit();

  std::cout << "paa paper: " << outcomes.size() << " tests, " << kCycles << " cycles each, rtol "
            << format_number(args.rtol) << ", wrote " << args.out_dir
            << "/figures.md, figures.json, " << outcomes.size() << " CSV files";
  if (args.plots) std::cout << ", fig9..fig12 _time/_loops/_pressures.png";
  std::cout << "\n";
  if (args.cross_check)
    std::cout << "  largest relative difference fast vs CVODE: "
              << (std::isfinite(worst) ? sci(worst, 2) : std::string("a run failed")) << " ("
              << worst_where << ")\n";
  for (const TestOutcome& o : outcomes)
    if (!o.fast.ok() || (args.cross_check && !o.cvode.ok()))
      std::cout << "  FAILED " << o.test.name << ": fast " << status_name(o.fast.status)
                << (args.cross_check ? std::string(", cvode ") + status_name(o.cvode.status)
                                     : std::string())
                << "\n";
  for (const std::string& e : plot_errors) std::cerr << "paa paper: warning: plot: " << e << "\n";
  return code;
}

void register_paper(CLI::App& app) {
  auto args = std::make_shared<PaperArgs>();
  CLI::App* cmd =
      app.add_subcommand("paper", "Reproduce the paper's Figures 9-12 (2 cycles per test)");
  cmd->add_option("--out", args->out_dir, "output folder")->capture_default_str();
  cmd->add_option("--rtol", args->rtol, "relative tolerance of both paths")
      ->check(rtol_check())
      ->capture_default_str();
  cmd->add_option("--points", args->points, "trajectory samples per test CSV")
      ->check(count_check(1, 1'000'000))
      ->capture_default_str();
  cmd->add_flag("--no-cross-check{false}", args->cross_check, "skip the CVODE re-runs");
  cmd->add_flag("--no-plots{false}", args->plots, "skip the PNG plots");
  cmd->callback([args]() { command_exit_code() = run_paper(*args); });
}

}  // namespace paa
