// What is written of the paper's experiments: app/paper_report.h.
#include "app/paper_report.h"

#include <cmath>
#include <sstream>

#include "app/io.h"
#include "app/plots.h"
#include "app/report_json.h"
#include "core/tables.h"
#include "core/text.h"
#include "studies/summary.h"

namespace paa {

namespace {

// No input file: the built-in device (MODEL.md 1) and the tests of paper_tests().
Config paper_input() {
  Config input;
  input.source = "<built-in default: the paper's tests>";
  return input;
}

nlohmann::json test_json(const PaperOutcome& o, bool cross_check) {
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
void figure_plots(const std::string& dir, int figure, const std::vector<PaperOutcome>& outcomes,
                  std::vector<std::string>* errors) {
  std::vector<Curve> time, loops, pressures;
  std::string what;
  for (const PaperOutcome& o : outcomes) {
    const PaperTest& t = o.test;
    if (t.figure != figure || !o.fast.ok()) continue;
    std::string legend;
    if (figure == 9) legend = t.model_label;
    if (figure == 10)
      legend = "v = " + fixed_decimals(t.speed, 2) +
               " m/s, f = " + fixed_decimals(t.frequency(), 3) + " Hz";
    if (figure >= 11) legend = "CTRL " + fixed_decimals(t.force_ref, 0) + " N";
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
    what = figure <= 10 ? "sine, a = 0.04 m, p_init " + fixed_decimals(t.p_init * 1e-6, 1) +
                              " MPa, CTRL " + fixed_decimals(t.force_ref, 0) + " N"
                        : "triangle 0.25 m/s, a = 0.04 m, p_init " +
                              fixed_decimals(t.p_init * 1e-6, 1) + " MPa";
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

// "How MODEL.md section 7 was read": the conditions the reproduction assumed and why.
std::string model_reading_notes() {
  const double kappa_prime = Device{}.gas.kappa_energy();
  std::string md;
  md += "\n## How MODEL.md section 7 was read\n\n";
  md +=
      "- **Amplitude and speed kept, frequency derived.** Figures 9 and 10 state amplitude "
      "0.04 m at 10 Hz and 20 Hz with speeds up to 0.25 and 0.5 m/s; a sine of amplitude a "
      "and frequency f peaks at 2 pi f a, so 0.04 m at 20 Hz would be 5 m/s. The "
      "reproduction keeps a = 0.04 m and the peak speed v and uses f = v / (2 pi a): " +
      fixed_decimals(0.25 / (2 * M_PI * 0.04), 3) + " Hz for 0.25 m/s and " +
      fixed_decimals(0.5 / (2 * M_PI * 0.04), 3) +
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
      fixed_decimals(kappa_prime, 5) +
      " (the adiabatic exponent of the energy model; kappa = 1.4 is used only in the valve "
      "law).\n";
  md += "- **Figure 10 setting:** p_init 0.5 MPa and CTRL 300 N are assumed (as Figure 9).\n";
  md += "- **Cycles:** " + std::to_string(kPaperCycles) +
        " cycles per test, starting from rest at z = 0 with the valve closed; the first "
        "cycle includes the start-up transient, hence the two energies per test.\n";
  md += "- Table 1's R differs from c_p - c_v by 0.8 J/(kg K): its values are used as given.\n";
  return md;
}

std::string energy_list(const SimulationResult& r) {
  std::string s;
  for (size_t i = 0; i < r.kinematic_figures.energy_per_cycle.size(); ++i)
    s += (i ? " / " : "") + fixed_decimals(r.kinematic_figures.energy_per_cycle[i], 3);
  return s;
}

}  // namespace

std::string figures_markdown(const PaperResult& result, const std::string& out_dir) {
  const std::vector<PaperOutcome>& outcomes = result.outcomes;
  const PaperSpec& args = result.spec;
  const double worst_overall = result.worst;
  const std::string& worst_where = result.worst_where;
  std::string md;
  md += "# The paper's experiments (Figures 9 to 12), reproduced\n\n";
  md += provenance_text(provenance_json(paper_input())) + "\n\n";
  md += "Generated by `paa paper --out " + out_dir +
        "` (app/paper_report.cpp); do not edit. "
        "SI units unless stated; pressures are absolute.\n\n";
  md += "Every test: " + std::to_string(kPaperCycles) +
        " cycles, amplitude 0.04 m, dF = 10 N, ideal relay (no sample period, no delay), the "
        "default device of MODEL.md 1. Figures from the fast path (DOPRI5) at rtol " +
        format_number(args.rtol) +
        ". Plots: figN_time.png (F_e against t), figN_loops.png "
        "(force-displacement loops), figN_pressures.png (p_C, p_D against t); one CSV per "
        "test (NAME.csv, columns of timeseries.csv).\n\n";
  MarkdownTable table({"test", "drive", "p_init [MPa]", "CTRL [N]", "model", "peak force [N]",
                       "min force [N]", "peak p_C [MPa]", "peak p_D [MPa]",
                       "energy per cycle [J] (cycle 1 / 2)", "valve switches", "status"});
  for (const PaperOutcome& o : outcomes) {
    const PaperTest& t = o.test;
    const std::string drive = t.drive == DriveKind::kSine
                                  ? "sine " + fixed_decimals(t.speed, 2) +
                                        " m/s peak, f = " + fixed_decimals(t.frequency(), 4) + " Hz"
                                  : "triangle " + fixed_decimals(t.speed, 2) +
                                        " m/s, f = " + fixed_decimals(t.frequency(), 4) + " Hz";
    const SimulationResult& r = o.fast;
    const KinematicFigures& k = r.kinematic_figures;
    // Undefined figures (a failed run: core/figures.h) are empty cells.
    std::string status = outcome_name(r.outcome);
    if (!r.ok()) status += ": " + r.message;
    table.add_row({t.name, drive, fixed_decimals(t.p_init * 1e-6, 1),
                   fixed_decimals(t.force_ref, 0), t.model_label, figure_cell(k.peak_force, 1.0, 2),
                   figure_cell(k.min_force, 1.0, 2), figure_cell(k.peak_pressure_C, 1e-6, 4),
                   figure_cell(k.peak_pressure_D, 1e-6, 4), energy_list(r),
                   std::to_string(r.valve_switches), status});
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
    for (const PaperOutcome& o : outcomes) {
      cross.add_row(
          {o.test.name, std::isfinite(o.max_rel) ? scientific_number(o.max_rel, 2) : "failed run",
           o.worst_figure,
           std::to_string(o.fast.valve_switches) + " / " + std::to_string(o.cvode.valve_switches),
           std::to_string(o.fast.stats.steps) + " / " + std::to_string(o.cvode.stats.steps),
           std::to_string(o.fast.stats.rhs_evaluations) + " / " +
               std::to_string(o.cvode.stats.rhs_evaluations),
           fixed_decimals(o.fast_time * 1e3, 2) + " / " + fixed_decimals(o.cvode_time * 1e3, 2)});
    }
    md += cross.str();
    md += "\n**Largest relative difference over all tests and figures: " +
          (std::isfinite(worst_overall) ? scientific_number(worst_overall, 2)
                                        : std::string("a run failed")) +
          "** (" + worst_where + ").\n";
  }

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
  md += model_reading_notes();
  return md;
}

nlohmann::json to_json(const PaperResult& result, const std::string& out_dir) {
  nlohmann::json j;
  j["format"] = "paa-paper/1";
  j["provenance"] = provenance_json(paper_input());
  j["generated_by"] = "paa paper --out " + out_dir;
  j["units"] = "SI: m, m/s, Hz, N, Pa (absolute), J, s";
  j["cycles_per_test"] = kPaperCycles;
  j["rtol"] = result.spec.rtol;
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
  for (const PaperOutcome& o : result.outcomes)
    j["tests"].push_back(test_json(o, result.spec.cross_check));
  if (result.spec.cross_check) {
    if (std::isfinite(result.worst)) {
      j["max_relative_difference_fast_vs_cvode"] = result.worst;
    } else {
      j["max_relative_difference_fast_vs_cvode"] = nullptr;
    }
    j["worst"] = result.worst_where;
  }
  return j;
}

std::vector<std::string> write_paper(const PaperResult& result, const std::string& dir,
                                     const std::string& out_dir, bool plots) {
  for (const PaperOutcome& o : result.outcomes)
    if (o.fast.ok())
      write_file_atomic(dir + "/" + o.test.name + ".csv", timeseries_csv(o.trajectory));
  std::vector<std::string> plot_errors;
  if (plots) {
    for (int figure : {9, 10, 11, 12}) figure_plots(dir, figure, result.outcomes, &plot_errors);
  }
  write_file_atomic(dir + "/figures.json", json_text(to_json(result, out_dir)));
  write_file_atomic(dir + "/figures.md", figures_markdown(result, out_dir));
  return plot_errors;
}

std::string paper_summary(const PaperResult& result, const std::string& out_dir, bool plots) {
  std::ostringstream s;
  s << "paa paper: " << result.outcomes.size() << " tests, " << kPaperCycles
    << " cycles each, rtol " << format_number(result.spec.rtol) << ", wrote " << out_dir
    << "/figures.md, figures.json, " << result.outcomes.size() << " CSV files";
  if (plots) s << ", fig9..fig12 _time/_loops/_pressures.png";
  s << "\n";
  if (result.spec.cross_check)
    s << "  largest relative difference fast vs CVODE: "
      << (std::isfinite(result.worst) ? scientific_number(result.worst, 2)
                                      : std::string("a run failed"))
      << " (" << result.worst_where << ")\n";
  for (const PaperOutcome& o : result.outcomes)
    if (!o.fast.ok() || (result.spec.cross_check && !o.cvode.ok()))
      s << "  FAILED " << o.test.name << ": fast " << status_name(o.fast.status)
        << (result.spec.cross_check ? std::string(", cvode ") + status_name(o.cvode.status)
                                    : std::string())
        << "\n";
  return s.str();
}

}  // namespace paa
