// sensitivity_report.cpp: the files of `paa sensitivity` from its result
// (app/sensitivity_report.h).
#include "app/sensitivity_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "app/io.h"
#include "app/plots.h"
#include "app/report_json.h"
#include "core/parameters.h"
#include "core/tables.h"
#include "core/text.h"
#include "studies/display_units.h"

namespace paa {

namespace {

constexpr int kNumLocal = static_cast<int>(std::size(kLocalParameters));
constexpr size_t kNumFigures = std::size(kSensitivityFigures);

// A number for people: 4 significant figures (core/text.h table_number).
std::string cell(double v) { return table_number(v); }
// A 95 % interval "[low, high]".
std::string interval(double low, double high) {
  return "[" + table_number(low) + ", " + table_number(high) + "]";
}

// One bar of a horizontal bar chart: per series its value and interval (low = high = value:
// none drawn).
struct Bar {
  std::string label;
  std::vector<double> value, low, high;
};

// A horizontal bar chart (a tornado: the bars sorted by the magnitude of the first series, the
// largest on top), one row per bar, the series side by side in each row, the intervals as error
// bars; the key below the plot, off the data. Columns of NAME.dat: label, then (value, low,
// high) per series, in display units.
bool tornado_chart(const std::string& dir, const std::string& name, const std::string& title,
                   const std::string& xlabel, const std::vector<std::string>& series,
                   std::vector<Bar> bars, bool intervals, std::string* error) {
  // Sorted ascending by |first value|: gnuplot's row 0 is at the bottom.
  std::stable_sort(bars.begin(), bars.end(), [](const Bar& a, const Bar& b) {
    return std::abs(a.value[0]) < std::abs(b.value[0]);
  });
  std::string dat = "# label, then per series: value low high (display units)\n";
  for (const Bar& b : bars) {
    dat += "\"" + b.label + "\"";  // a gnuplot data string (the registry's keys: no quotes)
    for (size_t i = 0; i < series.size(); ++i) {
      dat += " " + format_number(b.value[i]) + " " + format_number(b.low[i]) + " " +
             format_number(b.high[i]);
    }
    dat += "\n";
  }
  write_file_atomic(dir + "/" + name + ".dat", dat);
  const double n = static_cast<double>(series.size());
  const double h = 0.8 / n;  // [row] the height of one series' bar
  std::string plot = "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    const double off = -0.4 + h * (i + 0.5);
    const int v = 2 + 3 * static_cast<int>(i);
    plot += fmt::format(
        "{}'{}.dat' using ({}/2):($0+{}):(0):{}:($0+{}):($0+{}){} with boxxyerror fs solid 0.7 "
        "border -1 lc {} title {}",
        i ? ", " : "", name, "$" + std::to_string(v), format_number(off), v,
        format_number(off - h / 2), format_number(off + h / 2), i == 0 ? ":ytic(1)" : "", i + 1,
        gnuplot_quote(series[i]));
    if (intervals) {
      plot += fmt::format(
          ", '{}.dat' using {}:($0+{}):{}:{} with xerrorbars pt 7 ps 0.4 lw 1.5 lc rgb 'black' "
          "{}",
          name, v, format_number(off), v + 1, v + 2, i == 0 ? "title '95 % interval'" : "notitle");
    }
  }
  const std::string script = fmt::format(
      "{}\nset title {} noenhanced\nset xlabel {} noenhanced\nset ytics noenhanced\n"
      "set yrange [-0.6:{}]\nset grid xtics\nset yzeroaxis lt -1 lw 1.5\n"
      "{}\n{}\n",
      gnuplot_png_terminal(900, std::max(400, 140 + 60 * static_cast<int>(bars.size()))),
      gnuplot_quote(title), gnuplot_quote(xlabel), format_number(bars.size() - 0.4),
      series.size() > 1 || intervals ? "set key outside bottom center horizontal" : "unset key",
      plot);
  return run_gnuplot(dir, name, script, error);
}

// A figure's display unit and its label, "stroke_used [mm]".
DisplayUnit unit_of(const std::string& figure) { return figure_display(figure); }

// The rows mix parameters: their SI unit is a column of its own, and the value's header names it.
CsvTable local_csv_table() {
  return CsvTable({"test", "figure", "parameter", "value [parameter_unit]", "parameter_unit",
                   "d_ln_y_d_ln_p [-]", "method", "smooth", "forward [-]", "backward [-]", "note"});
}

void add_fd_row(CsvTable* csv, const char* test, const std::string& figure, SensitivityParameter p,
                double value, const LocalEntry& e) {
  const char* key = sensitivity_parameter_name(p);
  csv->add_row({test, figure, key, format_number(value), parameter_unit(key),
                e.ok ? format_number(e.value) : "", "central FD", e.smooth ? "yes" : "no",
                e.ok ? format_number(e.forward) : "", e.ok ? format_number(e.backward) : "",
                e.note});
}

// The local tornado chart of one impact figure: d ln y / d ln p per parameter, sorted.
std::string local_tornado_md(const SensitivityResult& res, size_t f, const std::string& dir) {
  std::vector<Bar> bars;
  for (int i = 0; i < kNumLocal; ++i) {
    const LocalEntry& e = res.impact[i][f];
    if (!e.ok) continue;
    const std::string label =
        std::string(sensitivity_parameter_name(kLocalParameters[i])) + (e.smooth ? "" : " (*)");
    bars.push_back({label, {e.value}, {e.value}, {e.value}});
  }
  const std::string fig = kSensitivityFigures[f];
  const std::string name = "tornado_local_" + fig;
  std::string err;
  const bool drawn =
      !bars.empty() &&
      tornado_chart(dir, name, "Local sensitivity of " + fig + " (impact)",
                    "d ln " + fig + " / d ln p [-]", {"d ln y / d ln p"}, bars, false, &err);
  if (bars.empty()) err = "no entry computed";
  return drawn ? fmt::format("![local {}]({}.png)\n\n", fig, name)
               : "(chart not drawn: " + err + ")\n\n";
}

// The page's header and the local impact table (its CSV rows into `csv`).
std::string local_impact_md(const SensitivityResult& res, CsvTable* csv, const std::string& dir) {
  const Scenario& base = res.base;
  std::string page = fmt::format(
      "# Sensitivity tables\n\n{}\n\nStudy `{}`. Design point: the study file's device; impact M = "
      "{} kg, v0 = {} m/s, force_ref = {} N, hysteresis = {} N, p_init = {} kPa.\n\n",
      // The seed of the global study's table (Morris; Sobol and the bootstrap derive theirs).
      provenance_text(provenance_json(
          res.spec.config,
          res.spec.global ? std::optional<unsigned long>(res.spec.morris.seed) : std::nullopt)),
      res.spec.path, cell(base.drive.impact.mass), cell(base.drive.impact.speed),
      cell(base.controller.force_ref), cell(base.controller.hysteresis),
      cell(1e-3 * base.initial.pressure_C));
  MarkdownTable local_md(
      {"parameter", "stroke_used [-]", "peak_deceleration [-]", "absorbed_fraction [-]"});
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
      cell(res.spec.rtol), cell(res.spec.relative_step), res.impact_switches);
  page += local_md.str() + "\n";
  for (auto& n : notes) page += "- " + n + "\n";
  if (!notes.empty()) page += "\n";
  page += "Tornado charts: the entries of each figure sorted by magnitude, (*) non-smooth.\n\n";
  for (size_t f = 0; f < kNumFigures; ++f) page += local_tornado_md(res, f, dir);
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
                    parameter_unit(sensitivity_parameter_name(r.parameter)),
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
      cell(spec.sine.amplitude), cell(spec.sine.frequency), spec.sine.cycles, cell(spec.rtol),
      cell(spec.relative_step));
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
             cell(kin.controller.force_ref), cell(kin.controller.hysteresis), res.relay_switches,
             cell(res.spec.rtol), cell(res.spec.relative_step)) +
         md.str() + "\n";
}

std::string global_header_md(const SensitivityResult& res) {
  const SensitivitySpec& spec = res.spec;
  std::string gtext = fmt::format("## Global\n\nParameters and ranges (uniform):\n\n");
  MarkdownTable rt({"parameter", "unit", "min", "max"});
  for (auto& r : spec.ranges) {
    const DisplayUnit u = parameter_display(r.name);
    rt.add_row({r.name, u.unit, cell(u.scale * r.min), cell(u.scale * r.max)});
  }
  gtext +=
      rt.str() +
      fmt::format(
          "\nMorris: {} trajectories, {} levels, seed {} ({} runs). Sobol: Saltelli sampling "
          "N = "
          "{} ({} runs), first order Saltelli 2010, total Jansen, {} bootstrap resamples (95 "
          "% percentile intervals), seed {}. Morris mu*: 95 % percentile interval of {} "
          "bootstrap resamples of the trajectories (their elementary effects), seed {}. Fast "
          "path, rtol {}.\n\n",
          spec.morris.trajectories, spec.morris.levels, spec.morris.seed, res.morris_runs,
          spec.saltelli.base_samples, res.sobol_runs, spec.saltelli.bootstrap, spec.saltelli.seed,
          spec.morris_bootstrap.resamples, spec.morris_bootstrap.seed, cell(spec.global_rtol));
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

// The Morris mu*-sigma plot of one figure: one labelled point per parameter, mu*'s interval as
// horizontal error bars, the line sigma = mu* (above it: an effect dominated by interactions or
// non-linearity, Morris 1991).
bool mu_sigma_chart(const std::string& dir, const std::string& name, const std::string& fig,
                    const DisplayUnit& u, const MorrisIndices& m,
                    const std::vector<SensitivityRange>& ranges, std::string* error) {
  // Labels: alternately above and below their point (neighbours near the origin overlap less).
  std::string dat = "# parameter mu* low high sigma label_dy (display units)\n";
  const bool ci = m.mu_star_low.size() == ranges.size();
  double x_top = 0, y_top = 0;
  for (size_t j = 0; j < ranges.size(); ++j) {
    const double lo = ci ? m.mu_star_low[j] : m.mu_star[j];
    const double hi = ci ? m.mu_star_high[j] : m.mu_star[j];
    dat += fmt::format("\"{}\" {} {} {} {} {}\n", ranges[j].name,
                       format_number(u.scale * m.mu_star[j]), format_number(u.scale * lo),
                       format_number(u.scale * hi), format_number(u.scale * m.sigma[j]),
                       j % 2 ? -1 : 1);
    x_top = std::max(x_top, u.scale * hi);
    y_top = std::max(y_top, u.scale * m.sigma[j]);
  }
  write_file_atomic(dir + "/" + name + ".dat", dat);
  if (!(x_top > 0)) x_top = 1;
  if (!(y_top > 0)) y_top = x_top;
  const std::string axis = fig + " per full range of the parameter [" + u.unit + "]";
  const std::string script = fmt::format(
      "{}\nset title {} noenhanced\nset xlabel {} noenhanced\nset ylabel {} noenhanced\n"
      "set xrange [0:{}]\nset yrange [0:{}]\nset grid\nset key outside bottom center horizontal\n"
      "plot x with lines dt 2 lc rgb 'gray40' title 'sigma = mu*', "
      "'{}.dat' using 2:5:3:4 with xerrorbars pt 7 ps 1.5 lc rgb '#1f5fa8' "
      "title 'mu* with its 95 % interval', "
      "'{}.dat' using 2:($5+$6*{}):1 with labels left offset 1,0 noenhanced font ',10' "
      "notitle\n",
      gnuplot_png_terminal(900, 650), gnuplot_quote("Morris mu* and sigma: " + fig),
      gnuplot_quote("mu*, " + axis), gnuplot_quote("sigma, " + axis), format_number(1.3 * x_top),
      format_number(1.25 * y_top), name, name, format_number(0.04 * y_top));
  return run_gnuplot(dir, name, script, error);
}

std::string morris_md(const SensitivityResult& res, size_t f, const std::string& dir,
                      CsvTable* mcsv) {
  const std::string fig = kSensitivityFigures[f];
  if (!res.morris[f]) return "Morris indices not computed: runs without the figure (above).\n\n";
  const MorrisIndices& m = *res.morris[f];
  const bool ci = !m.mu_star_low.empty();
  const std::vector<SensitivityRange>& ranges = res.spec.ranges;
  const DisplayUnit u = unit_of(fig);
  const std::string un = " [" + u.unit + "]";
  MarkdownTable mt({"parameter", "mu*" + un, "mu* 95 % CI" + un, "sigma" + un, "mu" + un});
  std::vector<Bar> bars;
  for (size_t j = 0; j < ranges.size(); ++j) {
    const double lo = ci ? m.mu_star_low[j] : m.mu_star[j];
    const double hi = ci ? m.mu_star_high[j] : m.mu_star[j];
    mt.add_row({ranges[j].name, cell(u.scale * m.mu_star[j]),
                ci ? interval(u.scale * lo, u.scale * hi) : "none (bootstrap = 0)",
                cell(u.scale * m.sigma[j]), cell(u.scale * m.mu[j])});
    mcsv->add_row({fig, ranges[j].name, figure_si_unit(fig), format_number(m.mu[j]),
                   format_number(m.mu_star[j]), ci ? format_number(lo) : "",
                   ci ? format_number(hi) : "", format_number(m.sigma[j])});
    bars.push_back({ranges[j].name, {u.scale * m.mu_star[j]}, {u.scale * lo}, {u.scale * hi}});
  }
  std::string err, err2;
  const std::string axis = "mu* of " + fig + " per full range of the parameter" + un;
  const bool drawn = tornado_chart(dir, "morris_" + fig, "Morris mu* (sorted): " + fig, axis,
                                   {"mu*"}, bars, ci, &err);
  const bool scatter = mu_sigma_chart(dir, "morris_mu_sigma_" + fig, fig, u, m, ranges, &err2);
  return "Morris elementary effects (per full range of the parameter, the figure in " + u.unit +
         "):\n\n" + mt.str() + "\n" + chart_md(drawn, "Morris " + fig, "morris_" + fig, err) +
         chart_md(scatter, "Morris mu*-sigma " + fig, "morris_mu_sigma_" + fig, err2);
}

std::string sobol_md(const SensitivityResult& res, size_t f, const std::string& dir,
                     CsvTable* scsv) {
  const std::string fig = kSensitivityFigures[f];
  if (!res.sobol[f]) return "Sobol indices not computed: runs without the figure (above).\n\n";
  const SobolIndices& s = *res.sobol[f];
  const std::vector<SensitivityRange>& ranges = res.spec.ranges;
  MarkdownTable sm({"parameter", "S1 [-]", "S1 95 % CI", "ST [-]", "ST 95 % CI"});
  std::vector<Bar> bars;
  for (size_t j = 0; j < ranges.size(); ++j) {
    sm.add_row({ranges[j].name, cell(s.first[j]), interval(s.first_low[j], s.first_high[j]),
                cell(s.total[j]), interval(s.total_low[j], s.total_high[j])});
    scsv->add_row({fig, ranges[j].name, format_number(s.first[j]), format_number(s.first_low[j]),
                   format_number(s.first_high[j]), format_number(s.total[j]),
                   format_number(s.total_low[j]), format_number(s.total_high[j])});
    // Sorted by the total index (the first series of the chart).
    bars.push_back({ranges[j].name,
                    {s.total[j], s.first[j]},
                    {s.total_low[j], s.first_low[j]},
                    {s.total_high[j], s.first_high[j]}});
  }
  std::string err;
  const bool drawn =
      tornado_chart(dir, "sobol_" + fig, "Sobol indices (sorted by ST): " + fig,
                    "index of the variance of " + fig + " [-]", {"total ST", "first order S1"},
                    bars, res.spec.saltelli.bootstrap > 0, &err);
  const DisplayUnit u = unit_of(fig);
  return fmt::format("Sobol indices (output variance {}{}):\n\n",
                     cell(u.scale * u.scale * s.variance),
                     u.unit == "-" ? "" : " " + u.unit + "^2") +
         sm.str() + "\n" + chart_md(drawn, "Sobol " + fig, "sobol_" + fig, err);
}

// The global section; writes its CSV files and charts.
std::string write_global(const SensitivityResult& res, const std::string& dir) {
  std::string gtext = global_header_md(res);
  // SI units; the figures' differ per row: a column of their own, named in the headers.
  CsvTable mcsv({"figure", "parameter", "figure_unit", "mu [figure_unit]", "mu_star [figure_unit]",
                 "mu_star_low [figure_unit]", "mu_star_high [figure_unit]", "sigma [figure_unit]"});
  CsvTable scsv({"figure", "parameter", "S1 [-]", "S1_low [-]", "S1_high [-]", "ST [-]",
                 "ST_low [-]", "ST_high [-]"});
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
  std::string page = local_impact_md(res, &csv, dir);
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
