#include "studies/sweep.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>

#include "core/distributed.h"
#include "core/parallel.h"
#include "core/parameters.h"
#include "core/scenario.h"
#include "core/simulate.h"
#include "core/tables.h"
#include "core/text.h"
#include "core/timer.h"
#include "core/version.h"
#include "optim/global_sensitivity.h"
#include "studies/display_units.h"
#include "studies/summary.h"
#include "studies/sweep_part.h"
#include "studies/work_estimate.h"

namespace paa {

namespace {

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
    r.kinematic_figures.cycles = cycles;
    r.kinematic_figures.energy_per_cycle.assign(cycles, 0.0);
  }
  std::vector<std::string> names;
  for (auto& [n, v] : figure_columns(r)) names.push_back(n);
  return names;
}

}  // namespace

SweepStudy read_sweep_study(const StudyFile& file) {
  SweepStudy s;
  s.source = file.path;
  s.hash = text_hash(file.text);
  s.base = file.config;
  const toml::table* sweep = file.study["sweep"].as_table();
  if (!sweep) throw InputError(file.path + ": [sweep]: missing table (required by paa sweep)");
  TomlTable t(file.path, "sweep", sweep);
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
    TomlTable p(file.path, fmt::format("sweep.parameter #{}", i + 1), params->get(i)->as_table());
    p.allow({"name", "min", "max", "points", "values"});
    SweepParameter sp;
    sp.name = p.string_or("name", "");
    if (sp.name.empty()) p.fail("name", "missing (required key)");
    if (!seen.insert(sp.name).second) p.fail("name", "\"" + sp.name + "\" is swept twice");
    Config probe = s.base;
    try {
      get_parameter(probe, sp.name);
    } catch (const InputError& e) {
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
        p.fail_value("max", format_number(sp.max),
                     fmt::format("must be > min = {}", format_number(sp.min)));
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
    // Every value (or end of the range) inside the parameter's physical range (the registry,
    // core/parameters.h), then every one must give a config that passes the config rules.
    const std::vector<double> checked =
        p.has("values") ? sp.values : std::vector<double>{sp.min, sp.max};
    for (size_t k = 0; k < checked.size(); ++k) {
      const double v = checked[k];
      if (std::string rule = check_parameter_value(sp.name, v, &s.warnings); !rule.empty()) {
        p.fail_value(p.has("values") ? fmt::format("values[{}]", k) : (k == 0 ? "min" : "max"),
                     format_number(v), rule);
      }
    }
    std::vector<double> ends = sp.ranged ? std::vector<double>{sp.min, sp.max} : sp.values;
    for (double v : ends) {
      Config c = s.base;
      set_parameter(&c, sp.name, v);
      if (std::string broken = check_config(c); !broken.empty()) {
        p.fail(sp.ranged ? "min/max" : "values",
               fmt::format("{} = {} breaks a config rule: {}", sp.name, format_number(v), broken));
      }
    }
    s.parameters.push_back(std::move(sp));
  }

  if (const double n = sweep_point_count(s); n > kMaxSweepPoints) {
    t.fail("parameter", fmt::format("the design has {:.3g} points: at most {:.0e} per sweep (each "
                                    "point and its row are kept in memory); split the study",
                                    n, kMaxSweepPoints));
  }
  for (const std::string& w : s.base.warnings) s.warnings.insert(s.warnings.begin(), w);

  const std::vector<std::string> figures = figure_names(s.base);
  auto is_figure = [&](const std::string& f) {
    return std::find(figures.begin(), figures.end(), f) != figures.end();
  };
  std::string figure_list;
  for (auto& f : figures) figure_list += (figure_list.empty() ? "" : ", ") + f;
  if (const toml::table* lim = t.subtable("limits").table()) {
    for (auto&& [key, node] : *lim) {
      const std::string f(key.str());
      TomlTable l(file.path, "sweep.limits", lim);
      if (!is_figure(f)) l.fail(f, "unknown figure (figures: " + figure_list + ")");
      TomlTable b(file.path, "sweep.limits." + f, node.as_table());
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
  if (const toml::table* h = t.subtable("heatmap").table()) {
    TomlTable hm(file.path, "sweep.heatmap", h);
    hm.allow({"figure", "x", "y"});
    s.heat_figure = hm.string_or("figure", "");
    s.heat_x = hm.string_or("x", "");
    s.heat_y = hm.string_or("y", "");
    if (!is_figure(s.heat_figure))
      hm.fail("figure", "unknown figure (figures: " + figure_list + ")");
    for (const std::string* axis : {&s.heat_x, &s.heat_y}) {
      bool found = false;
      for (auto& p : s.parameters) found = found || p.name == *axis;
      if (!found) {
        hm.fail_value(axis == &s.heat_x ? "x" : "y", "\"" + *axis + "\"",
                      "must name a [[sweep.parameter]]");
      }
    }
    if (s.heat_x == s.heat_y) hm.fail("y", "must differ from x");
  }
  return s;
}

double sweep_point_count(const SweepStudy& s) {
  double n = 1;
  bool any_ranged = false;
  for (const SweepParameter& p : s.parameters) {
    if (p.ranged) {
      any_ranged = true;
    } else {
      n *= static_cast<double>(p.values.size());
    }
  }
  return any_ranged ? n * s.samples : n;
}

std::string sweep_resume_key(const SweepStudy& s) {
  Fnv64 f;
  f.add(std::string("paa-sweep-parts/1 version " PAA_VERSION " program ") + program_hash() + "\n");
  f.add(to_toml(s.base));
  if (s.base.drive.kind == DriveKind::kTable) {
    f.add(std::string("table ") + std::to_string(s.base.drive.table.t.size()));
    for (double v : s.base.drive.table.t) f.add(v);
    for (double v : s.base.drive.table.z) f.add(v);
  }
  f.add(fmt::format("design {} samples {} seed {} chunk {} rtol {} integrator {}\n", s.lhs,
                    s.samples, s.seed, s.chunk_size, format_number(s.rtol),
                    integrator_name(s.integrator)));
  for (const SweepParameter& p : s.parameters) {
    f.add(fmt::format("parameter {} ranged {} {} {} n {}\n", p.name, p.ranged, format_number(p.min),
                      format_number(p.max), p.values.size()));
    for (double v : p.values) f.add(v);
  }
  for (const FigureLimit& l : s.limits) {
    f.add(fmt::format("limit {} {} {}\n", l.figure, l.min, l.max));
  }
  return f.hex();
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
    set_parameter(&c, s.parameters[i].name, inputs[i]);
  }
  return c;
}

std::vector<std::string> sweep_figure_names(const SweepStudy& s) { return figure_names(s.base); }

std::vector<std::string> sweep_header(const SweepStudy& s) {
  std::vector<std::string> h = {"point"};
  for (auto& p : s.parameters) h.push_back(with_unit(p.name, parameter_unit(p.name)));
  h.push_back("status");
  for (auto& f : figure_names(s.base)) h.push_back(with_unit(f, figure_si_unit(f)));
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

std::string compute_chunk(const SweepStudy& s, const std::vector<std::vector<double>>& points,
                          long c) {
  CsvTable t(sweep_header(s));
  const long begin = c * s.chunk_size;
  const long end = std::min<long>(begin + s.chunk_size, static_cast<long>(points.size()));
  for (long i = begin; i < end; ++i) t.add_row(sweep_row(s, i, points[i]));
  return t.str();
}

// What chunk c's part must hold (sweep_part.h).
ExpectedPart expected_part(const SweepStudy& s, const std::vector<std::vector<double>>& points,
                           const std::string& header_line, long c) {
  ExpectedPart e;
  e.header_line = header_line;
  e.first_point = c * s.chunk_size;
  const long end = std::min<long>(e.first_point + s.chunk_size, static_cast<long>(points.size()));
  for (long i = e.first_point; i < end; ++i) {
    std::vector<std::string> cells;
    for (double v : points[i]) cells.push_back(format_number(v));
    e.inputs.push_back(std::move(cells));
  }
  return e;
}

}  // namespace

SweepResult run_sweep(const SweepStudy& s, const SweepRunOptions& o, SweepChunkStore& store) {
  const int rank = process_rank(), size = process_count();
  SweepResult result;
  SweepRunReport& rep = result.report;
  rep.root = rank == 0;
  const int threads = o.threads > 0 ? o.threads : default_threads();
  // Sizes before work: the estimate from one run of the base design (work_estimate.h).
  SimulationOptions probe_options;
  probe_options.integrator = s.integrator;
  probe_options.settings.rtol = s.rtol;
  check_work("paa sweep", sweep_point_count(s), time_one_simulation(s.base, probe_options),
             threads * size, o.force);

  const std::vector<std::vector<double>> points = sweep_points(s);
  rep.points = static_cast<long>(points.size());
  rep.chunks = (rep.points + s.chunk_size - 1) / s.chunk_size;
  const std::string header_line = text_lines(CsvTable(sweep_header(s)).str()).at(0);

  // Rank 0 opens the store (which may refuse the study) and takes the chunks it holds.
  std::string refusal;
  std::vector<std::string> chunk_text(rank == 0 ? rep.chunks : 0);
  std::vector<char> missing(rep.chunks, 0);
  if (rank == 0) {
    try {
      store.open(sweep_resume_key(s));
    } catch (const std::exception& e) {
      refusal = e.what();
    }
    if (refusal.empty()) {
      for (long c = 0; c < rep.chunks; ++c) {
        std::optional<std::string> text = store.load(c, expected_part(s, points, header_line, c));
        if (text) {
          chunk_text[c] = std::move(*text);
        } else {
          missing[c] = 1;
        }
      }
      rep.chunks_rejected = store.rejected();
    }
  }
  // Every rank takes rank 0's refusal (its message) and its list of missing chunks.
  broadcast_text(&refusal);
  if (!refusal.empty()) throw InputError(refusal);
  std::string missing_text(missing.begin(), missing.end());
  broadcast_text(&missing_text);
  missing.assign(missing_text.begin(), missing_text.end());

  // The chunks this rank computes: those the store does not hold (rank 0 decided for all).
  std::vector<long> todo;  // the chunks the store does not hold (rank 0 decided for all)
  for (long c = 0; c < rep.chunks; ++c) {
    if (missing[c]) todo.push_back(c);
  }
  rep.chunks_skipped = rep.chunks - static_cast<long>(todo.size());

  const double t0 = now_seconds();
  std::vector<std::string> texts(todo.size());
  const auto chunk_points = [&](long c) {
    return std::min<long>(s.chunk_size, rep.points - c * s.chunk_size);
  };
  // The points this rank computes (MPI: todo[k] for k mod size == rank; core/distributed.h).
  long todo_points = 0;
  for (size_t k = rank; k < todo.size(); k += size) todo_points += chunk_points(todo[k]);
  std::atomic<long> done_points{0};
  // Every rank gets every chunk's text in the loop's message (rank 0 keeps them; an exception
  // of a chunk on any rank is thrown on every rank, none waits), and the points summed.
  const std::vector<long> computed = distributed_for(
      static_cast<long>(todo.size()),
      [threads](long n, const std::function<void(long)>& body) { parallel_for(n, threads, body); },
      [&](long k) {
        texts[k] = compute_chunk(s, points, todo[k]);
        // Kept as soon as it is done: an interrupted run keeps every finished chunk (on MPI rank
        // 0 keeps them all once the loop is done).
        if (size == 1) store.save(todo[k], texts[k]);
        if (o.on_progress) o.on_progress(done_points += chunk_points(todo[k]), todo_points);
      },
      [&](long k) { return texts[k]; }, [&](long k, std::string_view text) { texts[k] = text; },
      [&] { return std::vector<long>{todo_points}; });
  rep.computed = computed.at(0);
  if (rank == 0) {
    for (size_t k = 0; k < todo.size(); ++k) {
      if (size > 1) store.save(todo[k], texts[k]);
      chunk_text[todo[k]] = std::move(texts[k]);
    }
  }
  rep.seconds = now_seconds() - t0;
  if (rank != 0) return result;

  // Merge: the header once, then every chunk's rows in chunk order (all validated or computed
  // by this run).
  result.csv = header_line + "\n";
  for (long c = 0; c < rep.chunks; ++c) {
    const std::string& text = chunk_text[c];
    const size_t body = text.find('\n');
    if (body == std::string::npos) throw std::logic_error("sweep: a chunk without its header");
    result.csv.append(text, body + 1, std::string::npos);
  }
  return result;
}

}  // namespace paa
