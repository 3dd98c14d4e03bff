// sweep_report.cpp: summary.md, the heat maps and the throughput report of a sweep
// (app/sweep_report.h).
#include "app/sweep_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "app/io.h"
#include "app/plots.h"
#include "app/report_json.h"
#include "core/distributed.h"
#include "core/parallel.h"
#include "core/parameters.h"
#include "core/tables.h"
#include "core/text.h"
#include "core/timer.h"
#include "studies/display_units.h"

namespace paa {
namespace {

// A status text is one line of the report.
std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

// A CSV line of this sweep's own text (written by CsvTable: always well formed).
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  if (!split_csv_line(line, &cells)) throw std::logic_error("sweep: a malformed line of its own");
  return cells;
}

// A figure or parameter cell of a validated row (studies/sweep_part.h: empty or a finite number).
double cell_value(const std::string& cell) {
  const std::optional<double> v = parse_finite_number(cell);
  if (!v) throw std::logic_error("sweep: a cell that validation should have refused");
  return *v;
}

// The merged sweep.csv as cells.
struct SweepTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> figures;  // the figure names (header cells without their unit)
  size_t status_col = 0;             // after the point and the parameters

  bool feasible(size_t row) const { return rows[row][status_col] == "ok"; }
  // The column of a figure; a figure of another study is a programmer's error.
  size_t figure_col(const std::string& figure) const {
    const auto it = std::find(figures.begin(), figures.end(), figure);
    if (it == figures.end()) throw std::logic_error("sweep: a figure not in the table");
    return status_col + 1 + static_cast<size_t>(it - figures.begin());
  }
};

}  // namespace

nlohmann::json sweep_provenance_json(const SweepStudy& s) {
  // The seed only where the study draws random numbers (a Latin hypercube).
  return provenance_json(s.base, s.lhs ? std::optional<unsigned long>(s.seed) : std::nullopt);
}

nlohmann::json to_json(const SweepStudy& s, const SweepRunReport& report, int threads) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const SweepParameter& p : s.parameters) {
    parameters.push_back({{"name", p.name}, {"values", p.values}, {"ranged", p.ranged}});
    if (p.ranged) parameters.back().update({{"min", p.min}, {"max", p.max}});
  }
  nlohmann::json limits = nlohmann::json::object();
  for (const FigureLimit& l : s.limits) {
    // An open side of a limit is null (JSON has no infinity).
    limits[l.figure] = {{"min", std::isfinite(l.min) ? nlohmann::json(l.min) : nullptr},
                        {"max", std::isfinite(l.max) ? nlohmann::json(l.max) : nullptr}};
  }
  nlohmann::json j;
  j["provenance"] = sweep_provenance_json(s);
  j["study"] = {{"source", s.source},       {"design", s.lhs ? "lhs" : "grid"},
                {"samples", s.samples},     {"seed", s.seed},
                {"rtol", s.rtol},           {"integrator", integrator_name(s.integrator)},
                {"parameters", parameters}, {"limits", limits}};
  j["run"] = {{"points", report.points},
              {"computed", report.computed},
              {"chunks", report.chunks},
              {"seconds", report.seconds},
              {"threads", threads}};
  j["warnings"] = s.warnings;
  return j;
}

namespace {

SweepTable parse_table(const SweepStudy& s, const std::string& merged) {
  SweepTable t;
  const std::vector<std::string> lines = text_lines(merged);
  t.header = cells_of(lines.at(0));
  for (size_t i = 1; i < lines.size(); ++i) t.rows.push_back(cells_of(lines[i]));
  t.status_col = 1 + s.parameters.size();
  t.figures = sweep_figure_names(s);
  return t;
}

// A value for people: its display unit (studies/display_units.h), 4 significant figures.
std::string shown(double si, const DisplayUnit& u) { return table_number(u.scale * si); }
std::string shown_with_unit(double si, const DisplayUnit& u) {
  return shown(si, u) + (u.unit == "-" ? "" : " " + u.unit);
}

// The study: design, base, swept parameters, limits, warnings.
std::string study_md(const SweepStudy& s, size_t points) {
  std::string md = "# Design-space sweep\n\n";
  // The seed only where the study draws random numbers (a Latin hypercube).
  md += provenance_text(sweep_provenance_json(s)) + "\n\n";
  md += fmt::format("Study file: `{}` (FNV-1a hash {}). Design: {}", s.source, s.hash,
                    s.lhs ? fmt::format("Latin hypercube, {} samples, seed {}", s.samples, s.seed)
                          : "full-factorial grid");
  md += fmt::format(". {} points, integrator {} at rtol {}.\n\n", points,
                    integrator_name(s.integrator), table_number(s.rtol));
  md +=
      "Base design: the study file's config tables; swept parameters (sweep.csv holds them in "
      "SI units, the unit in the column name):\n\n";
  MarkdownTable pt({"parameter", "unit", "values"});
  for (auto& p : s.parameters) {
    const DisplayUnit u = parameter_display(p.name);
    std::string v;
    if (p.ranged) {
      v = fmt::format("LHS in [{}, {}]", shown(p.min, u), shown(p.max, u));
    } else {
      v = fmt::format("{} values, {} .. {}", p.values.size(), shown(p.values.front(), u),
                      shown(p.values.back(), u));
    }
    pt.add_row({p.name, u.unit, v});
  }
  md += pt.str() + "\n";
  if (!s.limits.empty()) {
    md += "Limits (a point breaking one has status limit_broken):\n\n";
    for (auto& l : s.limits) {
      const DisplayUnit u = figure_display(l.figure);
      md += fmt::format("- {}{}{}\n", l.figure,
                        std::isfinite(l.min) ? " >= " + shown_with_unit(l.min, u) : "",
                        std::isfinite(l.max) ? " <= " + shown_with_unit(l.max, u) : "");
    }
    md += "\n";
  }
  if (!s.warnings.empty()) {
    md += "Warnings (implausible values of the study file):\n\n";
    for (const std::string& w : s.warnings) md += "- " + w + "\n";
    md += "\n";
  }
  return md;
}

// The status of the points and the range of every figure over the feasible ones.
std::string figures_md(const SweepTable& t) {
  std::map<std::string, long> status_count;
  for (auto& r : t.rows) {
    std::string st = r[t.status_col];
    const auto colon = st.find(':');
    if (colon != std::string::npos) st = st.substr(0, colon);
    ++status_count[st];
  }
  MarkdownTable st({"status", "points"});
  for (auto& [k, v] : status_count) st.add_row({k, std::to_string(v)});
  std::string md = "Status of the points (feasible = ok):\n\n" + st.str() + "\n";
  MarkdownTable ft({"figure", "unit", "min (feasible)", "max (feasible)"});
  for (const std::string& f : t.figures) {
    const size_t c = t.figure_col(f);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < t.rows.size(); ++k) {
      if (!t.feasible(k) || t.rows[k][c].empty()) continue;
      const double v = cell_value(t.rows[k][c]);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    const DisplayUnit u = figure_display(f);
    if (std::isfinite(lo)) ft.add_row({f, u.unit, shown(lo, u), shown(hi, u)});
  }
  return md + "Figures over the feasible points:\n\n" + ft.str() + "\n";
}

// The figure the best feasible point is chosen by: the heat map's, else peak_deceleration of an
// impact (the figure a designer of an absorber bounds first) or the mean energy per cycle of a
// kinematic drive. `why` says which.
std::string best_figure(const SweepStudy& s, const SweepTable& t, std::string* why) {
  if (!s.heat_figure.empty()) {
    *why = "the heat map's figure";
    return s.heat_figure;
  }
  // Assumption: without a heat map the study names no figure; these are the defaults.
  for (const char* f : {"peak_deceleration", "energy_per_cycle_mean"}) {
    if (std::find(t.figures.begin(), t.figures.end(), f) != t.figures.end()) {
      *why = "the study names no heat-map figure: the default of its drive";
      return f;
    }
  }
  throw std::logic_error("sweep: a drive without peak_deceleration or energy_per_cycle_mean");
}

// "Best feasible point (lowest peak_deceleration, ...): point 12, test.speed = 3 m/s, ...: ..."
// among the rows `idx` (every row when empty); `where` ("" or " of this map") follows "point".
std::string best_md(const SweepStudy& s, const SweepTable& t, std::vector<size_t> idx = {},
                    const std::string& where = "") {
  if (idx.empty()) {
    for (size_t k = 0; k < t.rows.size(); ++k) idx.push_back(k);
  }
  std::string why;
  const std::string f = best_figure(s, t, &why);
  // A figure without a direction (a step count) is taken as lower is better.
  const bool higher = figure_goal(f) == FigureGoal::kHigher;
  const size_t c = t.figure_col(f);
  std::optional<size_t> best;
  double best_value = 0;
  for (size_t k : idx) {
    if (!t.feasible(k) || t.rows[k][c].empty()) continue;
    const double v = cell_value(t.rows[k][c]);
    // Ties: the first in point order stays (strict comparison).
    if (!best || (higher ? v > best_value : v < best_value)) best = k, best_value = v;
  }
  const std::string head = fmt::format("Best feasible point{} ({} {}: {})", where,
                                       higher ? "highest" : "lowest", f, why);
  if (!best) {
    return head +
           fmt::format(": none; no point of the {} is feasible (status ok).\n\n", idx.size());
  }
  const auto& r = t.rows[*best];
  std::string md = head + ": point " + r[0];
  for (size_t i = 0; i < s.parameters.size(); ++i) {
    md +=
        fmt::format(", {} = {}", s.parameters[i].name,
                    shown_with_unit(cell_value(r[1 + i]), parameter_display(s.parameters[i].name)));
  }
  md += fmt::format(": {} = {}", f, shown_with_unit(best_value, figure_display(f)));
  std::vector<std::string> others;
  for (const char* o : {"stroke_used", "peak_deceleration", "absorbed_fraction", "peak_pressure"}) {
    const auto it = std::find(t.figures.begin(), t.figures.end(), o);
    if (o == f || it == t.figures.end()) continue;
    const std::string& cell = r[t.figure_col(o)];
    if (!cell.empty())
      others.push_back(o + (" " + shown_with_unit(cell_value(cell), figure_display(o))));
  }
  if (!others.empty()) {
    md += " (";
    for (size_t i = 0; i < others.size(); ++i) md += (i ? ", " : "") + others[i];
    md += ")";
  }
  return md + ".\n\n";
}

// The plots of the points of one slice (fixed values of the other parameters, `label`): a heat
// map of a grid (image, the feasible boundary as the 0.5 contour of the feasibility indicator,
// the infeasible cells shaded) or a scatter plot of a Latin hypercube's samples.
struct SlicePlot {
  size_t xi = 0, yi = 0, fcol = 0;  // the x and y parameters, the figure's column
  DisplayUnit xu, yu, fu;           // their display units
  bool scatter = false;             // LHS: points, not an image
  double cb_min = 0, cb_max = 1;    // [display unit] the colour scale of every slice
};

// A value in a display unit for gnuplot: 12 significant figures, so that the grid's coordinates
// are regular (3e-6 m^2 * 1e6 is 2.9999999999999996 in binary; gnuplot's image needs a regular
// grid) while keeping far more digits than the plot resolves.
std::string plot_value(const std::string& si_cell, double scale) {
  return fmt::format("{:.12g}", scale * cell_value(si_cell));
}

// gnuplot data of a slice, in display units: blocks of constant x separated by blank lines.
std::string slice_data(const SweepStudy& s, const SweepTable& t, const SlicePlot& h,
                       std::vector<size_t> idx) {
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) {
    const double xa = cell_value(t.rows[a][1 + h.xi]), xb = cell_value(t.rows[b][1 + h.xi]);
    if (xa != xb) return xa < xb;
    return cell_value(t.rows[a][1 + h.yi]) < cell_value(t.rows[b][1 + h.yi]);
  });
  std::string dat = fmt::format("# {} {} {} feasible (display units; sweep.csv: SI)\n",
                                with_unit(s.heat_x, h.xu.unit), with_unit(s.heat_y, h.yu.unit),
                                with_unit(s.heat_figure, h.fu.unit));
  // An undefined figure is NaN, not a missing-data mark: a missing point breaks the image's grid
  // (gnuplot then draws a skewed band), a NaN pixel is left blank.
  std::string last_x;
  for (size_t k : idx) {
    const auto& r = t.rows[k];
    if (!last_x.empty() && r[1 + h.xi] != last_x) dat += "\n";
    last_x = r[1 + h.xi];
    dat += fmt::format(
        "{} {} {} {}\n", plot_value(r[1 + h.xi], h.xu.scale), plot_value(r[1 + h.yi], h.yu.scale),
        r[h.fcol].empty() ? "NaN" : plot_value(r[h.fcol], h.fu.scale), t.feasible(k) ? 1 : 0);
  }
  return dat;
}

std::string slice_script(const SweepStudy& s, const SlicePlot& h, const std::string& name,
                         const std::string& label) {
  const std::string x = "1", y = "2", f = "$3";  // slice_data: in display units
  std::string gp = gnuplot_png_terminal(900, 700) + "\n";
  if (!h.scatter) {
    gp += fmt::format(
        "# The feasible boundary: the 0.5 contour of the indicator status == ok on the grid.\n"
        "set table '{0}_boundary.dat'\nset contour base\nset cntrparam levels discrete 0.5\n"
        "unset surface\nsplot '{0}.dat' using {1}:{2}:4 notitle\nunset table\n"
        "unset contour\nset surface\nset view map\n",
        name, x, y);
  }
  gp += fmt::format(
      "set title {}\nset xlabel {}\nset ylabel {}\nset cblabel {}\n"
      "# One colour scale for every slice of the sweep (the speeds compared).\n"
      "set cbrange [{}:{}]\nset key outside bottom center horizontal\n"
      "# viridis (perceptually uniform, readable in grey): the black lines stay visible.\n"
      "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', "
      "1 '#fde725')\n",
      gnuplot_quote(s.heat_figure + (label.empty() ? "" : " at " + label)),
      gnuplot_quote(with_unit(s.heat_x, h.xu.unit)), gnuplot_quote(with_unit(s.heat_y, h.yu.unit)),
      gnuplot_quote(with_unit(s.heat_figure, h.fu.unit)), format_number(h.cb_min),
      format_number(h.cb_max));
  if (h.scatter) {
    gp += fmt::format(
        "set grid\nplot '{0}.dat' using {1}:{2}:($4>0.5?{3}:1/0) with points pt 7 ps 2 "
        "lc palette notitle, "
        "'{0}.dat' using {1}:{2}:($4>0.5?1/0:{3}) with points pt 6 ps 2 lw 2 lc palette "
        "notitle, "
        // A NaN figure (NaN != NaN): bottomed out or failed, drawn as a black cross.
        "'{0}.dat' using {1}:($3==$3?1/0:${2}) with points pt 2 ps 1.5 lw 2 lc rgb 'black' "
        "title 'no figure', "
        // The key's samples in grey (a palette colour has no single sample colour).
        "NaN with points pt 7 ps 2 lc rgb 'gray40' title 'feasible', "
        "NaN with points pt 6 ps 2 lw 2 lc rgb 'gray40' title 'infeasible'\n",
        name, x, y, f);
  } else {
    gp += fmt::format(
        "set autoscale fix\n"
        "plot '{0}.dat' using {1}:{2}:3 with image notitle, "
        "'{0}.dat' using {1}:{2}:(255):(255):(255):($4>0.5?0:150) with rgbalpha notitle, "
        "NaN with boxes fs solid 0.6 lc rgb '#d0d0d0' title 'infeasible (shaded)', "
        "'{0}_boundary.dat' using 1:2 with lines lw 5 lc rgb 'black' title 'feasible boundary', "
        "'{0}_boundary.dat' using 1:2 with lines lw 2 lc rgb 'white' notitle\n",
        name, x, y, f);
  }
  return gp;
}

std::string slice_md(const SweepStudy& s, const SweepTable& t, const SlicePlot& h,
                     const std::vector<size_t>& idx, const std::string& label, int n,
                     const std::string& dir) {
  long feasible = 0;
  for (size_t k : idx) feasible += t.feasible(k);
  const std::string name = fmt::format("{}_{}", h.scatter ? "scatter" : "heatmap", n);
  write_file_atomic(dir + "/" + name + ".dat", slice_data(s, t, h, idx));
  std::string error;
  if (!run_gnuplot(dir, name, slice_script(s, h, name, label), &error)) {
    std::fprintf(stderr, "paa sweep: warning: %s\n", error.c_str());
    return fmt::format("({} not drawn: {})\n\n", name, one_line(error));
  }
  const char* boundary = h.scatter       ? ""
                         : feasible == 0 ? " (no boundary: none feasible)"
                         : feasible == static_cast<long>(idx.size())
                             ? " (no boundary: all feasible)"
                             : "";
  return fmt::format("![{}]({}.png)\n\n{}: `{}.png`\n\n", label, name,
                     label.empty() ? "all points" : label, name) +
         fmt::format("{} of {} points feasible{}.\n\n", feasible, idx.size(), boundary) +
         (label.empty() ? "" : best_md(s, t, idx, " of this map"));
}

// Every slice's plot (one per combination of the other parameters' values; of a Latin
// hypercube, of the other grid parameters' values: its ranged ones are not sliced).
std::string slices_md(const SweepStudy& s, const SweepTable& t, const std::string& dir) {
  const size_t np = s.parameters.size();
  SlicePlot h;
  h.scatter = s.lhs;
  h.fcol = t.figure_col(s.heat_figure);
  for (size_t i = 0; i < np; ++i) {
    if (s.parameters[i].name == s.heat_x) h.xi = i;
    if (s.parameters[i].name == s.heat_y) h.yi = i;
  }
  h.xu = parameter_display(s.heat_x), h.yu = parameter_display(s.heat_y);
  h.fu = figure_display(s.heat_figure);
  // The colour scale: the figure's range over every point that has it (all slices).
  double lo = INFINITY, hi = -INFINITY;
  for (auto& r : t.rows) {
    if (r[h.fcol].empty()) continue;
    const double v = h.fu.scale * cell_value(r[h.fcol]);
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;  // no point has the figure: the plots are blank
  if (hi <= lo) {  // one value: a range around it (gnuplot refuses an empty cbrange)
    const double pad = std::max(std::abs(lo) * 0.01, 1e-12);
    lo -= pad, hi += pad;
  }
  h.cb_min = lo, h.cb_max = hi;
  std::map<std::vector<std::string>, std::vector<size_t>> slices;
  for (size_t k = 0; k < t.rows.size(); ++k) {
    std::vector<std::string> key;
    for (size_t i = 0; i < np; ++i) {
      if (i != h.xi && i != h.yi && !s.parameters[i].ranged) key.push_back(t.rows[k][1 + i]);
    }
    slices[key].push_back(k);
  }
  std::string md =
      h.scatter
          ? fmt::format(
                "Scatter plots of the Latin-hypercube samples: {} (colour) over {} (x) and {} "
                "(y); filled circles are feasible, open ones infeasible, black crosses "
                "have no figure (bottomed out or failed); one colour scale for every plot.\n\n",
                s.heat_figure, s.heat_x, s.heat_y)
          : fmt::format(
                "Heat maps of {} over {} (x) and {} (y); the black-and-white line is the "
                "boundary of the feasible region (the 0.5 contour of the indicator status == ok, "
                "linearly interpolated on the grid), the infeasible points are shaded light, "
                "failures are blank; one colour scale for every map.\n\n",
                s.heat_figure, s.heat_x, s.heat_y);
  int n = 0;
  for (auto& [key, idx] : slices) {
    std::string label;
    size_t ki = 0;
    for (size_t i = 0; i < np; ++i) {
      if (i == h.xi || i == h.yi || s.parameters[i].ranged) continue;
      label += (label.empty() ? "" : ", ") + s.parameters[i].name + " = " +
               shown_with_unit(cell_value(key[ki++]), parameter_display(s.parameters[i].name));
    }
    md += slice_md(s, t, h, idx, label, ++n, dir);
  }
  return md;
}

std::string run_md(const SweepRunReport& report, int threads) {
  if (report.computed == 0)
    return "This run: every chunk was already on disk (nothing simulated).\n";
  return fmt::format(
      "This run: {} points simulated in {:.2f} s on {} thread(s){} ({:.0f} simulations/s); {} of "
      "{} chunks were already on disk{}.\n",
      report.computed, report.seconds, threads,
      process_count() > 1 ? fmt::format(" x {} MPI ranks", process_count()) : "",
      report.computed / std::max(report.seconds, 1e-9), report.chunks_skipped, report.chunks,
      report.chunks_rejected > 0
          ? fmt::format(" ({} invalid parts were computed again)", report.chunks_rejected)
          : "");
}

}  // namespace

void write_sweep_reports(const SweepStudy& s, const std::string& dir, const std::string& merged,
                         const SweepRunReport& report, int threads) {
  const SweepTable t = parse_table(s, merged);
  std::string md = study_md(s, t.rows.size()) + figures_md(t) + best_md(s, t);
  if (!s.heat_figure.empty()) md += slices_md(s, t, dir);
  write_file_atomic(dir + "/summary.md", md + run_md(report, threads));
}

Throughput measure_sweep_throughput(const SweepStudy& s) {
  Throughput out;
  const auto points = sweep_points(s);
  out.points = points.size();
  try {
    out.load = text_lines(read_file("/proc/loadavg")).at(0);
  } catch (const std::exception&) {
  }
  for (int n : {1, 2}) {
    const double t0 = now_seconds();
    ThroughputRun run;
    run.threads = n;
    do {
      parallel_for(static_cast<long>(points.size()), n,
                   [&](long i) { sweep_row(s, i, points[i]); });
      run.simulations += static_cast<long>(points.size());
    } while (now_seconds() - t0 < 2.0);
    run.seconds = now_seconds() - t0;
    out.runs.push_back(run);
  }
  return out;
}

std::string throughput_md(const SweepStudy& s, const Throughput& t, const std::string& command) {
  std::string md = "# Sweep throughput\n\n";
  md += fmt::format(
      "Generated by `{}`: every point of the study ({} "
      "simulations per pass, integrator {}, rtol {}) simulated in memory (no files), passes "
      "repeated for at least 2 s of wall time per thread count.\n\n",
      command, t.points, integrator_name(s.integrator), table_number(s.rtol));
  MarkdownTable table({"threads", "simulations", "wall time [s]", "simulations/s"});
  for (const ThroughputRun& r : t.runs) {
    table.add_row({std::to_string(r.threads), std::to_string(r.simulations),
                   fmt::format("{:.3f}", r.seconds), fmt::format("{:.0f}", r.rate())});
  }
  return md + table.str() +
         fmt::format(
             "\nSpeed-up on 2 threads: {:.2f}. Machine: {} hardware "
             "threads reported; other work on the machine at the same "
             "time lowers these rates (load average before the run, "
             "/proc/loadavg: {}).\n",
             t.runs.at(1).rate() / t.runs.at(0).rate(), default_threads(), t.load);
}

}  // namespace paa
