// sweep_report.cpp: summary.md, the heat maps and the throughput report of a sweep
// (app/sweep_report.h).
#include "app/sweep_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "core/parallel.h"
#include "core/parameters.h"
#include "core/text.h"
#include "core/timer.h"
#include "studies/io.h"
#include "studies/plots.h"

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

// A figure or parameter cell of a validated row (sweep_parts.h: empty or a finite number).
double cell_value(const std::string& cell) {
  const std::optional<double> v = parse_finite_number(cell);
  if (!v) throw std::logic_error("sweep: a cell that validation should have refused");
  return *v;
}

// The merged sweep.csv as cells.
struct SweepTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  size_t status_col = 0;  // after the point and the parameters
};

SweepTable parse_table(const SweepStudy& s, const std::string& merged) {
  SweepTable t;
  const std::vector<std::string> lines = text_lines(merged);
  t.header = cells_of(lines.at(0));
  for (size_t i = 1; i < lines.size(); ++i) t.rows.push_back(cells_of(lines[i]));
  t.status_col = 1 + s.parameters.size();
  return t;
}

// The study: design, base, swept parameters, limits, warnings.
std::string study_md(const SweepStudy& s, size_t points) {
  std::string md = "# Design-space sweep\n\n";
  md += fmt::format("Study file: `{}` (FNV-1a hash {}). Design: {}", s.source, s.hash,
                    s.lhs ? fmt::format("Latin hypercube, {} samples, seed {}", s.samples, s.seed)
                          : "full-factorial grid");
  md += fmt::format(". {} points, integrator {} at rtol {}.\n\n", points,
                    integrator_name(s.integrator), format_number(s.rtol));
  md += "Base design: the study file's config tables; swept parameters:\n\n";
  MarkdownTable pt({"parameter", "values"});
  for (auto& p : s.parameters) {
    std::string v;
    if (p.ranged) {
      v = fmt::format("LHS in [{}, {}]", format_number(p.min), format_number(p.max));
    } else {
      v = fmt::format("{} values, {} .. {}", p.values.size(), format_number(p.values.front()),
                      format_number(p.values.back()));
    }
    pt.add_row({p.name, v});
  }
  md += pt.str() + "\n";
  if (!s.limits.empty()) {
    md += "Limits (a point breaking one has status limit_broken):\n\n";
    for (auto& l : s.limits) {
      md += fmt::format("- {}{}{}\n", l.figure,
                        std::isfinite(l.min) ? " >= " + format_number(l.min) : "",
                        std::isfinite(l.max) ? " <= " + format_number(l.max) : "");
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
  MarkdownTable ft({"figure", "min (feasible)", "max (feasible)"});
  for (size_t c = t.status_col + 1; c < t.header.size(); ++c) {
    double lo = INFINITY, hi = -INFINITY;
    for (auto& r : t.rows) {
      if (r[t.status_col] != "ok" || r[c].empty()) continue;
      const double v = cell_value(r[c]);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (std::isfinite(lo)) ft.add_row({t.header[c], format_number(lo), format_number(hi)});
  }
  return md + "Figures over the feasible points (SI units):\n\n" + ft.str() + "\n";
}

// One heat map: the points of one slice (fixed values of the other parameters, `label`).
struct HeatMap {
  size_t xi = 0, yi = 0, fcol = 0;  // the x and y parameters, the figure's column
};

// gnuplot grid data of a slice: blocks of constant x separated by blank lines.
std::string heat_data(const SweepTable& t, const HeatMap& h, std::vector<size_t> idx) {
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) {
    const double xa = cell_value(t.rows[a][1 + h.xi]), xb = cell_value(t.rows[b][1 + h.xi]);
    if (xa != xb) return xa < xb;
    return cell_value(t.rows[a][1 + h.yi]) < cell_value(t.rows[b][1 + h.yi]);
  });
  std::string dat = "# x y figure feasible\n";
  std::string last_x;
  for (size_t k : idx) {
    const auto& r = t.rows[k];
    if (!last_x.empty() && r[1 + h.xi] != last_x) dat += "\n";
    last_x = r[1 + h.xi];
    dat += fmt::format("{} {} {} {}\n", r[1 + h.xi], r[1 + h.yi],
                       r[h.fcol].empty() ? "?" : r[h.fcol], r[t.status_col] == "ok" ? 1 : 0);
  }
  return dat;
}

std::string heat_map_md(const SweepStudy& s, const SweepTable& t, const HeatMap& h,
                        const std::vector<size_t>& idx, const std::string& label, int n,
                        const std::string& dir) {
  long feasible = 0;
  for (size_t k : idx) feasible += t.rows[k][t.status_col] == "ok";
  const std::string name = fmt::format("heatmap_{}", n);
  write_file_atomic(dir + "/" + name + ".dat", heat_data(t, h, idx));
  const std::string script = fmt::format(
      "{}\nset datafile missing '?'\n"
      "set table '{}_boundary.dat'\nset contour base\nset cntrparam levels discrete 0.5\n"
      "unset surface\nsplot '{}.dat' using 1:2:4 notitle\nunset table\n"
      "unset contour\nset surface\nset view map\n"
      "set title {}\nset xlabel {}\nset ylabel {}\nset cblabel {}\n"
      "set key outside bottom center\n"
      "plot '{}.dat' using 1:2:3 with image notitle, "
      "'{}_boundary.dat' using 1:2 with lines lw 3 lc rgb 'white' title 'feasible boundary', "
      "'{}.dat' using 1:($4>0.5?$2:1/0) with points pt 7 ps 0.5 lc rgb 'black' "
      "title 'feasible points'\n",
      gnuplot_png_terminal(900, 700), name, name,
      gnuplot_quote(s.heat_figure + (label.empty() ? "" : " at " + label)),
      gnuplot_quote(s.heat_x + " [" + parameter_unit(s.heat_x) + "]"),
      gnuplot_quote(s.heat_y + " [" + parameter_unit(s.heat_y) + "]"),
      gnuplot_quote(s.heat_figure + " [SI]"), name, name, name);
  std::string error;
  if (!run_gnuplot(dir, name, script, &error)) {
    std::fprintf(stderr, "paa sweep: warning: %s\n", error.c_str());
    return fmt::format("(heat map {} not drawn: {})\n\n", name, one_line(error));
  }
  return fmt::format("![{}]({}.png)\n\n{}: `{}.png`\n\n", label, name,
                     label.empty() ? "all points" : label, name) +
         fmt::format("{} of {} points feasible{}.\n\n", feasible, idx.size(),
                     feasible == 0                               ? " (no boundary: none feasible)"
                     : feasible == static_cast<long>(idx.size()) ? " (no boundary: all feasible)"
                                                                 : "");
}

// Every slice's heat map (one per combination of the other parameters' values).
std::string heat_maps_md(const SweepStudy& s, const SweepTable& t, const std::string& dir) {
  const size_t np = s.parameters.size();
  HeatMap h;
  h.fcol = std::find(t.header.begin(), t.header.end(), s.heat_figure) - t.header.begin();
  for (size_t i = 0; i < np; ++i) {
    if (s.parameters[i].name == s.heat_x) h.xi = i;
    if (s.parameters[i].name == s.heat_y) h.yi = i;
  }
  std::map<std::vector<std::string>, std::vector<size_t>> slices;
  for (size_t k = 0; k < t.rows.size(); ++k) {
    std::vector<std::string> key;
    for (size_t i = 0; i < np; ++i) {
      if (i != h.xi && i != h.yi) key.push_back(t.rows[k][1 + i]);
    }
    slices[key].push_back(k);
  }
  std::string md = fmt::format(
      "Heat maps of {} over {} (x) and {} (y); the white line is the boundary of the feasible "
      "region (the 0.5 contour of the indicator status == ok, linearly interpolated on the "
      "grid); infeasible points are shown too, failures are blank.\n\n",
      s.heat_figure, s.heat_x, s.heat_y);
  int n = 0;
  for (auto& [key, idx] : slices) {
    std::string label;
    size_t ki = 0;
    for (size_t i = 0; i < np; ++i) {
      if (i == h.xi || i == h.yi) continue;
      label += (label.empty() ? "" : ", ") + s.parameters[i].name + " = " + key[ki++];
    }
    md += heat_map_md(s, t, h, idx, label, ++n, dir);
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
      sweep_mpi_size() > 1 ? fmt::format(" x {} MPI ranks", sweep_mpi_size()) : "",
      report.computed / std::max(report.seconds, 1e-9), report.chunks_skipped, report.chunks,
      report.chunks_rejected > 0
          ? fmt::format(" ({} invalid parts were computed again)", report.chunks_rejected)
          : "");
}

}  // namespace

void write_sweep_reports(const SweepStudy& s, const std::string& dir, const std::string& merged,
                         const SweepRunReport& report, int threads) {
  const SweepTable t = parse_table(s, merged);
  std::string md = study_md(s, t.rows.size()) + figures_md(t);
  if (!s.heat_figure.empty()) md += heat_maps_md(s, t, dir);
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
      command, t.points, integrator_name(s.integrator), format_number(s.rtol));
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
