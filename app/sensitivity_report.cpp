// sensitivity_report.cpp: the files of `paa sensitivity` from its result
// (app/sensitivity_report.h).
#include "app/sensitivity_report.h"

#include <fmt/format.h>

#include <cmath>

#include "core/parameters.h"
#include "core/text.h"
#include "studies/io.h"
#include "studies/plots.h"

namespace paa {

namespace {

constexpr int kNumLocal = static_cast<int>(std::size(kLocalParameters));
constexpr size_t kNumFigures = std::size(kSensitivityFigures);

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

CsvTable local_csv_table() {
  return CsvTable({"test", "figure", "parameter", "value", "d_ln_y_d_ln_p", "method", "smooth",
                   "forward", "backward", "note"});
}

void add_fd_row(CsvTable* csv, const char* test, const std::string& figure, SensitivityParameter p,
                double value, const LocalEntry& e) {
  csv->add_row({test, figure, sensitivity_parameter_name(p), format_number(value),
                e.ok ? format_number(e.value) : "", "central FD", e.smooth ? "yes" : "no",
                e.ok ? format_number(e.forward) : "", e.ok ? format_number(e.backward) : "",
                e.note});
}

// The page's header and the local impact table (its CSV rows into `csv`).
std::string local_impact_md(const SensitivityResult& res, CsvTable* csv) {
  const Scenario& base = res.base;
  std::string page = fmt::format(
      "# Sensitivity tables\n\nStudy `{}`. Design point: the study file's device; impact M = "
      "{} kg, v0 = {} m/s, force_ref = {} N, hysteresis = {} N, p_init = {} Pa.\n\n",
      res.spec.path, format_number(base.drive.impact.mass), format_number(base.drive.impact.speed),
      format_number(base.controller.force_ref), format_number(base.controller.hysteresis),
      format_number(base.initial.pressure_C));
  MarkdownTable local_md({"parameter", "stroke_used", "peak_deceleration", "absorbed_fraction"});
  std::vector<std::string> notes;
  for (int i = 0; i < kNumLocal; ++i) {
    const SensitivityParameter p = kLocalParameters[i];
    std::vector<std::string> row = {sensitivity_parameter_name(p)};
    for (size_t f = 0; f < kNumFigures; ++f) {
      const LocalEntry& e = res.impact[i][f];
      add_fd_row(csv, "impact", kSensitivityFigures[f], p, parameter_value(base, p), e);
      std::string c = e.ok ? cell(e.value) : "n/a";
      if (!e.smooth || !e.ok) {
        notes.push_back(fmt::format("{} / {}: {}", sensitivity_parameter_name(p),
                                    kSensitivityFigures[f], e.note));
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
      format_number(res.spec.rtol), format_number(res.spec.relative_step), res.impact_switches);
  page += local_md.str() + "\n";
  for (auto& n : notes) page += "- " + n + "\n";
  if (!notes.empty()) page += "\n";
  return page;
}

std::string kinematic_open_md(const SensitivityResult& res, CsvTable* csv) {
  const SensitivitySpec& spec = res.spec;
  const KinematicSensitivity& ks = res.kinematic;
  MarkdownTable kin_md({"parameter", "CVODES forward", "central FD", "relative difference"});
  std::string kin_text;
  if (!ks.ok) {
    kin_text = "CVODES forward sensitivity failed: " + ks.message + "\n\n";
  } else {
    for (const KinematicOpenRow& r : res.kinematic_rows) {
      const LocalEntry& fd = r.fd;
      const double rel =
          fd.ok ? std::abs(r.cvodes - fd.value) / std::max(std::abs(fd.value), 1e-12) : 0;
      kin_md.add_row({sensitivity_parameter_name(r.parameter), cell(r.cvodes),
                      fd.ok ? cell(fd.value) : "n/a",
                      fd.ok ? fmt::format("{:.1e}", rel) : fd.note});
      csv->add_row({"sine_valve_open", "energy_per_cycle_mean",
                    sensitivity_parameter_name(r.parameter), format_number(r.value),
                    format_number(r.cvodes), "CVODES forward", "yes", "", "", ""});
      if (fd.ok)
        add_fd_row(csv, "sine_valve_open", "energy_per_cycle_mean", r.parameter, r.value, fd);
    }
    kin_text = fmt::format(
        "Mean energy per cycle {} J over {} cycles; CVODES {} steps. force_ref and hysteresis "
        "do not act (no relay).\n\n",
        cell(res.kinematic_energy), ks.energy_per_cycle.size(), ks.steps);
  }
  std::string page = fmt::format(
      "## Local, kinematic sine with the valve held open: energy per cycle\n\nSine a = {} m, f "
      "= {} Hz, {} cycles, valve open throughout (smooth: no switching). CVODES forward "
      "sensitivities (staggered, rtol {}) against central differences of simulate() (CVODE "
      "path, same rtol, h = {}).\n\n",
      format_number(spec.sine.amplitude), format_number(spec.sine.frequency), spec.sine.cycles,
      format_number(spec.rtol), format_number(spec.relative_step));
  return page + kin_text + kin_md.str() + "\n";
}

std::string kinematic_relay_md(const SensitivityResult& res, CsvTable* csv) {
  const Scenario& kin = res.relay_scenario;
  MarkdownTable md({"parameter", "d ln E / d ln p", "smooth"});
  for (int i = 0; i < kNumLocal; ++i) {
    const LocalEntry& e = res.relay[i];
    const auto p = kLocalParameters[i];
    md.add_row(
        {sensitivity_parameter_name(p), e.ok ? cell(e.value) : "n/a", e.smooth ? "yes" : e.note});
    add_fd_row(csv, "sine_relay", "energy_per_cycle_mean", p, parameter_value(kin, p), e);
  }
  return fmt::format(
             "## Local, kinematic sine with the relay: energy per cycle\n\nSame sine, relay "
             "force_ref = {} N, dF = {} N ({} valve switches): central differences of "
             "simulate() (fast path, rtol {}, h = {}).\n\n",
             format_number(kin.controller.force_ref), format_number(kin.controller.hysteresis),
             res.relay_switches, format_number(res.spec.rtol),
             format_number(res.spec.relative_step)) +
         md.str() + "\n";
}

std::string global_header_md(const SensitivityResult& res) {
  const SensitivitySpec& spec = res.spec;
  std::string gtext = fmt::format("## Global\n\nParameters and ranges (uniform):\n\n");
  MarkdownTable rt({"parameter", "min", "max"});
  for (auto& r : spec.ranges) rt.add_row({r.name, format_number(r.min), format_number(r.max)});
  gtext += rt.str() +
           fmt::format(
               "\nMorris: {} trajectories, {} levels, seed {} ({} runs). Sobol: Saltelli sampling "
               "N = "
               "{} ({} runs), first order Saltelli 2010, total Jansen, {} bootstrap resamples (95 "
               "% percentile intervals), seed {}. Fast path, rtol {}.\n\n",
               spec.morris.trajectories, spec.morris.levels, spec.morris.seed, res.morris_runs,
               spec.saltelli.base_samples, res.sobol_runs, spec.saltelli.bootstrap,
               spec.saltelli.seed, format_number(spec.global_rtol));
  // Runs whose figure is undefined (core/figures.h) cannot enter the estimators.
  MarkdownTable ft({"figure", "runs without it, Morris", "runs without it, Sobol"});
  for (size_t f = 0; f < kNumFigures; ++f)
    ft.add_row({kSensitivityFigures[f], std::to_string(res.morris_failures[f]),
                std::to_string(res.sobol_failures[f])});
  gtext +=
      "Runs that failed or leave the figure undefined (a bottomed-out impact has its "
      "stroke, = stroke, but no peak deceleration or absorbed fraction); a figure "
      "with any is not estimated:\n\n" +
      ft.str() + "\n";
  return gtext;
}

// A chart's Markdown: its image, or why it was not drawn.
std::string chart_md(bool drawn, const std::string& what, const std::string& file,
                     const std::string& error) {
  return drawn ? fmt::format("![{}]({}.png)\n\n", what, file)
               : "(chart not drawn: " + error + ")\n\n";
}

std::string morris_md(const SensitivityResult& res, size_t f, const std::string& dir,
                      CsvTable* mcsv) {
  const std::string fig = kSensitivityFigures[f];
  if (!res.morris[f]) return "Morris indices not computed: runs without the figure (above).\n\n";
  const MorrisIndices& m = *res.morris[f];
  const std::vector<SensitivityRange>& ranges = res.spec.ranges;
  MarkdownTable mt({"parameter", "mu*", "sigma", "mu"});
  std::string dat = "# parameter mu* 0 mu* sigma 0 sigma\n";
  for (size_t j = 0; j < ranges.size(); ++j) {
    mt.add_row({ranges[j].name, cell(m.mu_star[j]), cell(m.sigma[j]), cell(m.mu[j])});
    mcsv->add_row({fig, ranges[j].name, format_number(m.mu[j]), format_number(m.mu_star[j]),
                   format_number(m.sigma[j])});
    dat += fmt::format("\"{}\" {} {} {} {} {} {}\n", ranges[j].name, m.mu_star[j], m.mu_star[j],
                       m.mu_star[j], m.sigma[j], m.sigma[j], m.sigma[j]);
  }
  std::string err;
  const bool drawn = bar_chart(dir, "morris_" + fig, "Morris: " + fig, fig + " per parameter range",
                               {"mu*", "sigma"}, dat, &err);
  return "Morris elementary effects (per full range of the parameter, figure in SI):\n\n" +
         mt.str() + "\n" + chart_md(drawn, "Morris " + fig, "morris_" + fig, err);
}

std::string sobol_md(const SensitivityResult& res, size_t f, const std::string& dir,
                     CsvTable* scsv) {
  const std::string fig = kSensitivityFigures[f];
  if (!res.sobol[f]) return "Sobol indices not computed: runs without the figure (above).\n\n";
  const SobolIndices& s = *res.sobol[f];
  const std::vector<SensitivityRange>& ranges = res.spec.ranges;
  MarkdownTable sm({"parameter", "S1", "S1 95 % CI", "ST", "ST 95 % CI"});
  std::string dat = "# parameter S1 low high ST low high\n";
  for (size_t j = 0; j < ranges.size(); ++j) {
    sm.add_row({ranges[j].name, cell(s.first[j]),
                fmt::format("[{:.3g}, {:.3g}]", s.first_low[j], s.first_high[j]), cell(s.total[j]),
                fmt::format("[{:.3g}, {:.3g}]", s.total_low[j], s.total_high[j])});
    scsv->add_row({fig, ranges[j].name, format_number(s.first[j]), format_number(s.first_low[j]),
                   format_number(s.first_high[j]), format_number(s.total[j]),
                   format_number(s.total_low[j]), format_number(s.total_high[j])});
    dat += fmt::format("\"{}\" {} {} {} {} {} {}\n", ranges[j].name, s.first[j], s.first_low[j],
                       s.first_high[j], s.total[j], s.total_low[j], s.total_high[j]);
  }
  std::string err;
  const bool drawn = bar_chart(dir, "sobol_" + fig, "Sobol indices: " + fig, "index [-]",
                               {"first order S1", "total ST"}, dat, &err);
  return fmt::format("Sobol indices (output variance {}):\n\n", cell(s.variance)) + sm.str() +
         "\n" + chart_md(drawn, "Sobol " + fig, "sobol_" + fig, err);
}

// The global section; writes its CSV files and charts.
std::string write_global(const SensitivityResult& res, const std::string& dir) {
  std::string gtext = global_header_md(res);
  CsvTable mcsv({"figure", "parameter", "mu", "mu_star", "sigma"});
  CsvTable scsv({"figure", "parameter", "S1", "S1_low", "S1_high", "ST", "ST_low", "ST_high"});
  for (size_t f = 0; f < kNumFigures; ++f) {
    gtext += std::string("### ") + kSensitivityFigures[f] + "\n\n";
    gtext += morris_md(res, f, dir, &mcsv);
    gtext += sobol_md(res, f, dir, &scsv);
  }
  write_file_atomic(dir + "/global_morris.csv", mcsv.str());
  write_file_atomic(dir + "/global_sobol.csv", scsv.str());
  write_file_atomic(dir + "/global.md", gtext);
  return gtext;
}

}  // namespace

void write_sensitivity(const SensitivityResult& res, const std::string& dir) {
  CsvTable csv = local_csv_table();
  std::string page = local_impact_md(res, &csv);
  page += kinematic_open_md(res, &csv);
  page += kinematic_relay_md(res, &csv);
  write_file_atomic(dir + "/local.csv", csv.str());
  if (res.spec.global) page += write_global(res, dir);
  if (!res.spec.warnings.empty()) {
    page += "## Warnings\n\nImplausible values of the study file:\n\n";
    for (const std::string& w : res.spec.warnings) page += "- " + w + "\n";
  }
  write_file_atomic(dir + "/local.md", page.substr(0, page.find("## Global")));
  write_file_atomic(dir + "/sensitivity.md", page);
}

}  // namespace paa
