#include "studies/sweep.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "core/scenario.h"
#include "core/simulate.h"
#include "optim/global_sensitivity.h"
#include "studies/io.h"
#include "studies/plots.h"
#include "studies/summary.h"

#ifdef PAA_WITH_MPI
// Every call uses its PMPI_ name: Debian's sequential MUMPS (linked through Ipopt) exports fake
// MPI_Init / MPI_Comm_rank / MPI_Finalize that would otherwise shadow OpenMPI's.
#include <mpi.h>
#endif

namespace paa {

namespace fs = std::filesystem;

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A status text is one CSV cell on one line.
std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

// The figure column names of the base drive (same for every point of a sweep).
std::vector<std::string> figure_names(const Config& base) {
  SimulationResult r;
  r.impact = base.drive.kind == DriveKind::kImpact;
  if (!r.impact) {
    int cycles = 1;
    if (base.drive.kind == DriveKind::kSine) cycles = base.drive.sine.cycles;
    if (base.drive.kind == DriveKind::kTriangle) cycles = base.drive.triangle.cycles;
    r.kinematic_figures.energy_per_cycle.assign(cycles, 0.0);
  }
  std::vector<std::string> names;
  for (auto& [n, v] : figure_columns(r)) names.push_back(n);
  return names;
}

// Splits one CSV line (RFC 4180 quoting, no embedded newlines: one_line guarantees it).
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string l = text.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
    start = end + 1;
  }
  return lines;
}

}  // namespace

SweepStudy read_sweep_study(const StudyFile& file) {
  SweepStudy s;
  s.source = file.path;
  s.hash = text_hash(file.text);
  s.base = file.config;
  const toml::table* sweep = file.study["sweep"].as_table();
  if (!sweep) throw StudyError(file.path + ": [sweep]: missing table (required by paa sweep)");
  StudyTable t(file.path, "sweep", sweep);
  t.allow({"design", "samples", "seed", "chunk_size", "rtol", "integrator", "heatmap", "parameter",
           "limits"});
  const std::string design = t.string_or("design", "grid");
  if (design != "grid" && design != "lhs") t.fail("design", "must be \"grid\" or \"lhs\"");
  s.lhs = design == "lhs";
  s.seed = static_cast<uint64_t>(t.integer_or("seed", 1, 0, INT64_MAX));
  s.samples = static_cast<int>(t.integer_or("samples", 0, 1, 10'000'000));
  if (s.lhs && !t.has("samples")) t.fail("samples", "missing (required for design = \"lhs\")");
  if (!s.lhs && t.has("samples")) t.fail("samples", "only for design = \"lhs\"");
  if (!s.lhs && t.has("seed")) t.fail("seed", "only for design = \"lhs\"");
  s.chunk_size = static_cast<int>(t.integer_or("chunk_size", 32, 1, 1'000'000));
  s.rtol = t.number_or("rtol", 1e-8);
  if (!(s.rtol >= 1e-13 && s.rtol <= 1e-3)) t.fail("rtol", "must be in [1e-13, 1e-3]");
  const std::string integ = t.string_or("integrator", "fast");
  if (integ != "fast" && integ != "cvode") t.fail("integrator", "must be \"fast\" or \"cvode\"");
  s.integrator = integ == "fast" ? IntegratorKind::kFast : IntegratorKind::kCvode;

  const toml::array* params = t.array_of_tables("parameter");
  if (!params || params->empty()) t.fail("parameter", "missing: at least one [[sweep.parameter]]");
  std::set<std::string> seen;
  for (size_t i = 0; i < params->size(); ++i) {
    StudyTable p(file.path, fmt::format("sweep.parameter #{}", i + 1), params->get(i)->as_table());
    p.allow({"name", "min", "max", "points", "values"});
    SweepParameter sp;
    sp.name = p.string_or("name", "");
    if (sp.name.empty()) p.fail("name", "missing (required key)");
    if (!seen.insert(sp.name).second) p.fail("name", "\"" + sp.name + "\" is swept twice");
    Config probe = s.base;
    try {
      get_parameter(probe, sp.name);
    } catch (const StudyError& e) {
      p.fail("name", e.what());
    }
    if (p.has("values")) {
      if (p.has("min") || p.has("max") || p.has("points")) {
        p.fail("values", "give either values or min/max(/points), not both");
      }
      sp.values = p.numbers("values");
    } else {
      sp.min = p.number("min");
      sp.max = p.number("max");
      if (!(sp.max > sp.min))
        p.fail("max", fmt::format("= {}: must be > min = {}", sp.max, sp.min));
      if (s.lhs) {
        if (p.has("points")) p.fail("points", "not used with design = \"lhs\" (use samples)");
        sp.ranged = true;
      } else {
        const int n = static_cast<int>(p.integer_or("points", 0, 2, 100000));
        if (!p.has("points")) p.fail("points", "missing (required for a grid range)");
        for (int k = 0; k < n; ++k) sp.values.push_back(sp.min + (sp.max - sp.min) * k / (n - 1));
        sp.values.back() = sp.max;
      }
    }
    // Every end of the range must give a config that passes the config rules.
    std::vector<double> ends = sp.ranged ? std::vector<double>{sp.min, sp.max} : sp.values;
    for (double v : ends) {
      Config c = s.base;
      apply_parameter(&c, sp.name, v);
      if (std::string broken = check_config(c); !broken.empty()) {
        p.fail(sp.ranged ? "min/max" : "values",
               fmt::format("{} = {} breaks a config rule: {}", sp.name, format_number(v), broken));
      }
    }
    s.parameters.push_back(std::move(sp));
  }

  const std::vector<std::string> figures = figure_names(s.base);
  auto is_figure = [&](const std::string& f) {
    return std::find(figures.begin(), figures.end(), f) != figures.end();
  };
  std::string figure_list;
  for (auto& f : figures) figure_list += (figure_list.empty() ? "" : ", ") + f;
  if (const toml::table* lim = t.subtable("limits")) {
    for (auto&& [key, node] : *lim) {
      const std::string f(key.str());
      StudyTable l(file.path, "sweep.limits", lim);
      if (!is_figure(f)) l.fail(f, "unknown figure (figures: " + figure_list + ")");
      StudyTable b(file.path, "sweep.limits." + f, node.as_table());
      if (!node.is_table()) l.fail(f, "must be a table { min = .., max = .. }");
      b.allow({"min", "max"});
      FigureLimit fl;
      fl.figure = f;
      fl.min = b.number_or("min", fl.min);
      fl.max = b.number_or("max", fl.max);
      if (!b.has("min") && !b.has("max")) b.fail("max", "give min, max or both");
      s.limits.push_back(fl);
    }
  }
  if (const toml::table* h = t.subtable("heatmap")) {
    StudyTable hm(file.path, "sweep.heatmap", h);
    hm.allow({"figure", "x", "y"});
    s.heat_figure = hm.string_or("figure", "");
    s.heat_x = hm.string_or("x", "");
    s.heat_y = hm.string_or("y", "");
    if (!is_figure(s.heat_figure))
      hm.fail("figure", "unknown figure (figures: " + figure_list + ")");
    for (const std::string* axis : {&s.heat_x, &s.heat_y}) {
      bool found = false;
      for (auto& p : s.parameters) found = found || (p.name == *axis && !p.ranged);
      if (!found) {
        hm.fail(axis == &s.heat_x ? "x" : "y",
                "= \"" + *axis + "\": must name a grid (non-lhs) [[sweep.parameter]]");
      }
    }
    if (s.heat_x == s.heat_y) hm.fail("y", "must differ from x");
  }
  return s;
}

std::vector<std::vector<double>> sweep_points(const SweepStudy& s) {
  // Full factorial over the value lists (the last parameter fastest); with lhs, each
  // combination is crossed with the same Latin hypercube over the ranged parameters.
  std::vector<int> listed, ranged;
  for (int i = 0; i < static_cast<int>(s.parameters.size()); ++i) {
    (s.parameters[i].ranged ? ranged : listed).push_back(i);
  }
  UnitDesign lhs;
  if (!ranged.empty()) lhs = latin_hypercube(s.samples, static_cast<int>(ranged.size()), s.seed);
  long combos = 1;
  for (int i : listed) combos *= static_cast<long>(s.parameters[i].values.size());
  const long inner = ranged.empty() ? 1 : static_cast<long>(lhs.size());
  std::vector<std::vector<double>> points;
  points.reserve(combos * inner);
  for (long c = 0; c < combos; ++c) {
    std::vector<double> x(s.parameters.size());
    long rest = c;
    for (int k = static_cast<int>(listed.size()) - 1; k >= 0; --k) {
      const auto& v = s.parameters[listed[k]].values;
      x[listed[k]] = v[rest % v.size()];
      rest /= static_cast<long>(v.size());
    }
    for (long j = 0; j < inner; ++j) {
      for (size_t r = 0; r < ranged.size(); ++r) {
        const SweepParameter& p = s.parameters[ranged[r]];
        x[ranged[r]] = p.min + (p.max - p.min) * lhs[j][r];
      }
      points.push_back(x);
    }
  }
  return points;
}

Config point_config(const SweepStudy& s, const std::vector<double>& inputs) {
  Config c = s.base;
  for (size_t i = 0; i < s.parameters.size(); ++i) {
    apply_parameter(&c, s.parameters[i].name, inputs[i]);
  }
  return c;
}

std::vector<std::string> sweep_header(const SweepStudy& s) {
  std::vector<std::string> h = {"point"};
  for (auto& p : s.parameters) h.push_back(p.name);
  h.push_back("status");
  for (auto& f : figure_names(s.base)) h.push_back(f);
  return h;
}

std::vector<std::string> sweep_row(const SweepStudy& s, long index,
                                   const std::vector<double>& inputs) {
  std::vector<std::string> row = {std::to_string(index)};
  for (double v : inputs) row.push_back(format_number(v));
  const size_t n_figures = figure_names(s.base).size();
  const Config c = point_config(s, inputs);
  if (std::string broken = check_config(c); !broken.empty()) {
    row.push_back(one_line("invalid: " + broken));
    row.resize(row.size() + n_figures);
    return row;
  }
  SimulationOptions opt;
  opt.integrator = s.integrator;
  opt.settings.rtol = s.rtol;
  const SimulationResult r = simulate(make_scenario(c), opt);
  if (!r.ok()) {
    row.push_back(one_line(fmt::format("failure: {}: {}", outcome_name(r.outcome), r.message)));
    row.resize(row.size() + n_figures);
    return row;
  }
  const auto figures = figure_columns(r);
  std::string status = "ok";
  if (r.impact && !stopped_the_body(r.outcome)) {
    status = outcome_name(r.outcome);  // bottomed_out or time_limit: some figures are empty
  } else {
    for (const FigureLimit& l : s.limits) {
      for (auto& [name, value] : figures) {
        if (name != l.figure || !value) continue;
        if (*value > l.max) {
          status = fmt::format("limit_broken: {} > {}", name, format_number(l.max));
        } else if (*value < l.min) {
          status = fmt::format("limit_broken: {} < {}", name, format_number(l.min));
        }
      }
      if (status != "ok") break;
    }
  }
  row.push_back(status);
  for (auto& [name, value] : figures) {
    row.push_back(value && std::isfinite(*value) ? format_number(*value) : "");
  }
  return row;
}

namespace {

std::string chunk_path(const std::string& dir, long c) {
  return fmt::format("{}/parts/chunk_{:06d}.csv", dir, c);
}

std::string compute_chunk(const SweepStudy& s, const std::vector<std::vector<double>>& points,
                          long c) {
  CsvTable t(sweep_header(s));
  const long begin = c * s.chunk_size;
  const long end = std::min<long>(begin + s.chunk_size, static_cast<long>(points.size()));
  for (long i = begin; i < end; ++i) t.add_row(sweep_row(s, i, points[i]));
  return t.str();
}

// A part on disk is used when it is a whole CSV of the expected header and row count (it was
// written atomically, so anything else is not ours).
bool chunk_valid(const std::string& path, const std::string& header_line, long rows) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  const std::vector<std::string> lines = lines_of(read_file(path));
  return !lines.empty() && lines[0] == header_line && static_cast<long>(lines.size()) == rows + 1;
}

int mpi_rank() {
#ifdef PAA_WITH_MPI
  int init = 0;
  PMPI_Initialized(&init);
  if (init) {
    int r = 0;
    PMPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
  }
#endif
  return 0;
}
int mpi_size() {
#ifdef PAA_WITH_MPI
  int init = 0;
  PMPI_Initialized(&init);
  if (init) {
    int n = 1;
    PMPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
  }
#endif
  return 1;
}

struct HeatSlice {
  std::string label;  // the fixed values of the other parameters
  std::string file;
};

// summary.md and heat maps from the merged sweep.csv.
void write_reports(const SweepStudy& s, const std::string& dir, const std::string& merged,
                   const SweepRunReport& report, int threads) {
  const std::vector<std::string> lines = lines_of(merged);
  const std::vector<std::string> header = split_csv_line(lines.at(0));
  std::vector<std::vector<std::string>> rows;
  for (size_t i = 1; i < lines.size(); ++i) rows.push_back(split_csv_line(lines[i]));
  const size_t np = s.parameters.size();
  const size_t status_col = 1 + np;
  std::map<std::string, long> status_count;
  for (auto& r : rows) {
    std::string st = r[status_col];
    const auto colon = st.find(':');
    if (colon != std::string::npos) st = st.substr(0, colon);
    ++status_count[st];
  }
  std::string md = "# Design-space sweep\n\n";
  md += fmt::format("Study file: `{}` (FNV-1a hash {}). Design: {}", s.source, s.hash,
                    s.lhs ? fmt::format("Latin hypercube, {} samples, seed {}", s.samples, s.seed)
                          : "full-factorial grid");
  md += fmt::format(". {} points, integrator {} at rtol {}.\n\n", rows.size(),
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
  MarkdownTable st({"status", "points"});
  for (auto& [k, v] : status_count) st.add_row({k, std::to_string(v)});
  md += "Status of the points (feasible = ok):\n\n" + st.str() + "\n";
  // Range of every figure over the feasible points.
  MarkdownTable ft({"figure", "min (feasible)", "max (feasible)"});
  for (size_t c = status_col + 1; c < header.size(); ++c) {
    double lo = INFINITY, hi = -INFINITY;
    for (auto& r : rows) {
      if (r[status_col] != "ok" || r[c].empty()) continue;
      const double v = std::stod(r[c]);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (std::isfinite(lo)) ft.add_row({header[c], format_number(lo), format_number(hi)});
  }
  md += "Figures over the feasible points (SI units):\n\n" + ft.str() + "\n";

  if (!s.heat_figure.empty()) {
    const size_t fcol = std::find(header.begin(), header.end(), s.heat_figure) - header.begin();
    size_t xi = 0, yi = 0;
    for (size_t i = 0; i < np; ++i) {
      if (s.parameters[i].name == s.heat_x) xi = i;
      if (s.parameters[i].name == s.heat_y) yi = i;
    }
    // One slice per combination of the other parameters' values.
    std::map<std::vector<std::string>, std::vector<size_t>> slices;
    for (size_t k = 0; k < rows.size(); ++k) {
      std::vector<std::string> key;
      for (size_t i = 0; i < np; ++i) {
        if (i != xi && i != yi) key.push_back(rows[k][1 + i]);
      }
      slices[key].push_back(k);
    }
    md += fmt::format(
        "Heat maps of {} over {} (x) and {} (y); the white line is the boundary of the feasible "
        "region (the 0.5 contour of the indicator status == ok, linearly interpolated on the "
        "grid); infeasible points are shown too, failures are blank.\n\n",
        s.heat_figure, s.heat_x, s.heat_y);
    int n = 0;
    for (auto& [key, idx] : slices) {
      ++n;
      std::string label;
      size_t ki = 0;
      for (size_t i = 0; i < np; ++i) {
        if (i == xi || i == yi) continue;
        label += (label.empty() ? "" : ", ") + s.parameters[i].name + " = " + key[ki++];
      }
      // gnuplot grid data: blocks of constant x separated by blank lines.
      std::vector<size_t> sorted = idx;
      std::sort(sorted.begin(), sorted.end(), [&](size_t a, size_t b) {
        const double xa = std::stod(rows[a][1 + xi]), xb = std::stod(rows[b][1 + xi]);
        if (xa != xb) return xa < xb;
        return std::stod(rows[a][1 + yi]) < std::stod(rows[b][1 + yi]);
      });
      long feasible = 0;
      for (size_t k : idx) feasible += rows[k][status_col] == "ok";
      std::string dat = "# x y figure feasible\n";
      std::string last_x;
      for (size_t k : sorted) {
        const auto& r = rows[k];
        if (!last_x.empty() && r[1 + xi] != last_x) dat += "\n";
        last_x = r[1 + xi];
        dat += fmt::format("{} {} {} {}\n", r[1 + xi], r[1 + yi], r[fcol].empty() ? "?" : r[fcol],
                           r[status_col] == "ok" ? 1 : 0);
      }
      const std::string name = fmt::format("heatmap_{}", n);
      write_file_atomic(dir + "/" + name + ".dat", dat);
      const std::string script = fmt::format(
          "{}\nset output '{}.png'\nset datafile missing '?'\n"
          "set table '{}_boundary.dat'\nset contour base\nset cntrparam levels discrete 0.5\n"
          "unset surface\nsplot '{}.dat' using 1:2:4 notitle\nunset table\n"
          "unset contour\nset surface\nset view map\n"
          "set title {}\nset xlabel {}\nset ylabel {}\nset cblabel {}\n"
          "set key outside bottom center\n"
          "plot '{}.dat' using 1:2:3 with image notitle, "
          "'{}_boundary.dat' using 1:2 with lines lw 3 lc rgb 'white' title 'feasible boundary', "
          "'{}.dat' using 1:($4>0.5?$2:1/0) with points pt 7 ps 0.5 lc rgb 'black' "
          "title 'feasible points'\n",
          gnuplot_png_terminal(900, 700), name, name, name,
          gnuplot_quote(s.heat_figure + (label.empty() ? "" : " at " + label)),
          gnuplot_quote(s.heat_x + " [" + parameter_unit(s.heat_x) + "]"),
          gnuplot_quote(s.heat_y + " [" + parameter_unit(s.heat_y) + "]"),
          gnuplot_quote(s.heat_figure + " [SI]"), name, name, name);
      std::string error;
      if (run_gnuplot(dir, name, script, &error)) {
        md += fmt::format("![{}]({}.png)\n\n{}: `{}.png`\n\n", label, name,
                          label.empty() ? "all points" : label, name);
        md +=
            fmt::format("{} of {} points feasible{}.\n\n", feasible, idx.size(),
                        feasible == 0 ? " (no boundary: none feasible)"
                        : feasible == static_cast<long>(idx.size()) ? " (no boundary: all feasible)"
                                                                    : "");
      } else {
        md += fmt::format("(heat map {} not drawn: {})\n\n", name, one_line(error));
        std::fprintf(stderr, "paa sweep: warning: %s\n", error.c_str());
      }
    }
  }
  if (report.computed > 0) {
    md += fmt::format(
        "This run: {} points simulated in {:.2f} s on {} thread(s){} ({:.0f} simulations/s); {} of "
        "{} chunks were already on disk.\n",
        report.computed, report.seconds, threads,
        mpi_size() > 1 ? fmt::format(" x {} MPI ranks", mpi_size()) : "",
        report.computed / std::max(report.seconds, 1e-9), report.chunks_skipped, report.chunks);
  } else {
    md += "This run: every chunk was already on disk (nothing simulated).\n";
  }
  write_file_atomic(dir + "/summary.md", md);
}

}  // namespace

SweepRunReport run_sweep(const SweepStudy& s, const SweepRunOptions& o) {
  const int rank = mpi_rank(), size = mpi_size();
  SweepRunReport rep;
  rep.root = rank == 0;
  const std::vector<std::vector<double>> points = sweep_points(s);
  rep.points = static_cast<long>(points.size());
  rep.chunks = (rep.points + s.chunk_size - 1) / s.chunk_size;
  const std::string parts = o.out_dir + "/parts";
  const std::string hash_file = parts + "/study.hash";
  const std::string header_line = lines_of(CsvTable(sweep_header(s)).str()).at(0);

  // Rank 0 checks (and may reset) the part folder; the others wait for it.
  std::string refusal;
  if (rank == 0) {
    make_directories(parts);
    std::error_code ec;
    if (fs::exists(hash_file, ec)) {
      const std::string old = lines_of(read_file(hash_file)).at(0);
      if (old != s.hash) {
        if (!o.restart) {
          refusal = fmt::format(
              "{}: holds parts of a different study file (hash {} != {} of {}); rerun with "
              "--restart to discard them, or choose another --out",
              parts, old, s.hash, s.source);
        } else {
          for (auto& e : fs::directory_iterator(parts)) fs::remove(e.path());
        }
      }
    }
    if (refusal.empty()) write_file_atomic(hash_file, s.hash + "\n");
  }
#ifdef PAA_WITH_MPI
  if (size > 1) {
    int refused = refusal.empty() ? 0 : 1;
    PMPI_Bcast(&refused, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (refused && rank != 0) refusal = "refused by rank 0";
  }
#endif
  if (!refusal.empty()) throw StudyError(refusal);

  // The chunks this rank computes: those without a valid part (rank 0 decides for all).
  std::vector<long> todo;
  std::vector<char> missing(rep.chunks, 0);
  if (rank == 0) {
    for (long c = 0; c < rep.chunks; ++c) {
      const long rows = std::min<long>(s.chunk_size, rep.points - c * s.chunk_size);
      missing[c] = !chunk_valid(chunk_path(o.out_dir, c), header_line, rows);
    }
  }
#ifdef PAA_WITH_MPI
  if (size > 1)
    PMPI_Bcast(missing.data(), static_cast<int>(rep.chunks), MPI_CHAR, 0, MPI_COMM_WORLD);
#endif
  long n_missing = 0;
  for (long c = 0; c < rep.chunks; ++c) {
    if (!missing[c]) continue;
    if (n_missing++ % size == rank) todo.push_back(c);
  }
  rep.chunks_skipped = rep.chunks - n_missing;

  const int threads = o.threads > 0 ? o.threads : default_threads();
  std::unique_ptr<Progress> progress;
  if (!o.quiet && rank == 0) {
    progress = std::make_unique<Progress>("paa sweep", static_cast<long>(todo.size()));
  }
  const double t0 = now_seconds();
  std::vector<std::string> texts(todo.size());
  parallel_for(static_cast<long>(todo.size()), threads, [&](long k) {
    texts[k] = compute_chunk(s, points, todo[k]);
    // Written as soon as it is done: an interrupted run keeps every finished chunk.
    if (size == 1) write_file_atomic(chunk_path(o.out_dir, todo[k]), texts[k]);
    if (progress) progress->advance();
  });
  for (long c : todo) {
    rep.computed += std::min<long>(s.chunk_size, rep.points - c * s.chunk_size);
  }
#ifdef PAA_WITH_MPI
  if (size > 1) {
    // Gather: every rank sends its (chunk, text) pairs to rank 0, which writes them.
    if (rank != 0) {
      long n = static_cast<long>(todo.size());
      PMPI_Send(&n, 1, MPI_LONG, 0, 1, MPI_COMM_WORLD);
      for (size_t k = 0; k < todo.size(); ++k) {
        long meta[2] = {todo[k], static_cast<long>(texts[k].size())};
        PMPI_Send(meta, 2, MPI_LONG, 0, 2, MPI_COMM_WORLD);
        PMPI_Send(texts[k].data(), static_cast<int>(texts[k].size()), MPI_CHAR, 0, 3,
                  MPI_COMM_WORLD);
      }
      long total = 0;
      PMPI_Reduce(&rep.computed, &total, 1, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
    } else {
      for (size_t k = 0; k < todo.size(); ++k)
        write_file_atomic(chunk_path(o.out_dir, todo[k]), texts[k]);
      for (int r = 1; r < size; ++r) {
        long n = 0;
        PMPI_Recv(&n, 1, MPI_LONG, r, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        for (long k = 0; k < n; ++k) {
          long meta[2];
          PMPI_Recv(meta, 2, MPI_LONG, r, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          std::string text(meta[1], '\0');
          PMPI_Recv(text.data(), static_cast<int>(meta[1]), MPI_CHAR, r, 3, MPI_COMM_WORLD,
                    MPI_STATUS_IGNORE);
          write_file_atomic(chunk_path(o.out_dir, meta[0]), text);
        }
      }
      long total = 0;
      PMPI_Reduce(&rep.computed, &total, 1, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
      rep.computed = total;
    }
  }
#endif
  rep.seconds = now_seconds() - t0;
  if (progress) progress->finish();
  if (rank != 0) return rep;

  // Merge: the header once, then every part's rows in chunk order.
  std::string merged = header_line + "\n";
  for (long c = 0; c < rep.chunks; ++c) {
    const std::vector<std::string> lines = lines_of(read_file(chunk_path(o.out_dir, c)));
    if (lines.empty() || lines[0] != header_line) {
      throw StudyError(chunk_path(o.out_dir, c) + ": not a part of this sweep (header differs)");
    }
    for (size_t i = 1; i < lines.size(); ++i) merged += lines[i] + "\n";
  }
  write_file_atomic(o.out_dir + "/sweep.csv", merged);
  if (o.plots) write_reports(s, o.out_dir, merged, rep, threads);
  return rep;
}

void register_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "Design-space sweep (grid or Latin hypercube) of a study file, resumable");
  auto study = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("sweep_out");
  auto threads = std::make_shared<int>(0);
  auto restart = std::make_shared<bool>(false);
  auto throughput = std::make_shared<std::string>();
  cmd->add_option("study", *study, "study TOML file ([sweep] table and config tables)")->required();
  cmd->add_option("--out", *out, "output folder (parts/, sweep.csv, summary.md, heat maps)");
  cmd->add_option("--threads", *threads, "worker threads (0 = all cores)");
  cmd->add_flag("--restart", *restart, "discard the parts of a different study file");
  cmd->add_option("--throughput-report", *throughput,
                  "instead of the sweep: time every point on 1 and 2 threads, write FILE (md)");
  cmd->callback([=] {
    const SweepStudy s = read_sweep_study(read_study(*study, {"sweep"}));
    if (!throughput->empty()) {
      const auto points = sweep_points(s);
      std::string md = "# Sweep throughput\n\n";
      md += fmt::format(
          "Generated by `paa sweep {} --throughput-report {}`: every point of the study ({} "
          "simulations per pass, integrator {}, rtol {}) simulated in memory (no files), passes "
          "repeated for at least 2 s of wall time per thread count.\n\n",
          *study, *throughput, points.size(), integrator_name(s.integrator), format_number(s.rtol));
      MarkdownTable t({"threads", "simulations", "wall time [s]", "simulations/s"});
      double first = 0;
      // The whole point set is run again until at least 2 s have passed (a timing of a few
      // milliseconds would say nothing); the rate is simulations / wall time.
      std::string load = "unknown";
      try {
        load = lines_of(read_file("/proc/loadavg")).at(0);
      } catch (const std::exception&) {
      }
      for (int n : {1, 2}) {
        const double t0 = now_seconds();
        long sims = 0;
        do {
          parallel_for(static_cast<long>(points.size()), n,
                       [&](long i) { sweep_row(s, i, points[i]); });
          sims += static_cast<long>(points.size());
        } while (now_seconds() - t0 < 2.0);
        const double dt = now_seconds() - t0;
        const double rate = sims / dt;
        if (n == 1) first = rate;
        t.add_row({std::to_string(n), std::to_string(sims), fmt::format("{:.3f}", dt),
                   fmt::format("{:.0f}", rate)});
        std::printf("%d thread(s): %ld simulations in %.3f s (%.0f /s)\n", n, sims, dt, rate);
        if (n == 2) {
          md += t.str() + fmt::format(
                              "\nSpeed-up on 2 threads: {:.2f}. Machine: {} hardware "
                              "threads reported; other work on the machine at the same "
                              "time lowers these rates (load average before the run, "
                              "/proc/loadavg: {}).\n",
                              rate / first, default_threads(), load);
        }
      }
      make_directories(fs::path(*throughput).parent_path().empty()
                           ? "."
                           : fs::path(*throughput).parent_path().string());
      write_file_atomic(*throughput, md);
      return;
    }
    SweepRunOptions o;
    o.out_dir = *out;
    o.threads = *threads;
    o.restart = *restart;
    const SweepRunReport r = run_sweep(s, o);
    if (r.root) {
      std::printf(
          "paa sweep: %ld points (%s%s), %ld simulated now in %.2f s on %d MPI rank(s), %ld/%ld "
          "chunks reused; %s/sweep.csv, %s/summary.md\n",
          r.points, s.lhs ? "lhs, seed " : "grid", s.lhs ? std::to_string(s.seed).c_str() : "",
          r.computed, r.seconds, mpi_size(), r.chunks_skipped, r.chunks, out->c_str(),
          out->c_str());
    }
  });
}

}  // namespace paa
