// thresholds.cpp: the thresholds job (studies/thresholds.h): the study file read and checked
// whole, then one search per cell of the grid. Nothing here writes a file.
#include "studies/thresholds.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "core/parallel.h"
#include "core/parameters.h"
#include "core/scenario.h"
#include "core/simulate.h"
#include "core/text.h"
#include "core/toml_reader.h"
#include "optim/line_search.h"
#include "studies/study_file.h"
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
    // A dense scan, then the golden section on the bracket of the best scan point's neighbours
    // (optim/line_search.h scan_golden_max; minimising: the score is minus the peak
    // deceleration, -infinity for an infeasible trial, and no refinement when every scan point
    // is). Capped: each step shrinks the bracket by 0.618, so kMaxRefineSteps (100) reach a
    // factor 1e-21, far below any tolerance the study file may set; a tolerance below the
    // floating point spacing of the forces can then not make the loop endless.
    ScanGoldenSearch search;
    search.min = s.force_min;
    search.max = s.force_max;
    search.points = s.force_points;
    search.bracket = 1.0;
    search.golden_steps = kMaxRefineSteps;
    search.tolerance = s.refine_tolerance;
    const ScanGoldenResult r = scan_golden_max(search, [&](double f) {
      Trial t = run(base, f, h, s);
      const double v = t.objective;
      consider(f, h, std::move(t));
      return -v;
    });
    if (!std::isfinite(r.scan_score)) continue;
    if (h == s.hysteresis.front() || -r.scan_score < cell.scan_best_deceleration) {
      cell.scan_best_force = r.scan_x;
      cell.scan_best_deceleration = -r.scan_score;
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

namespace {

// Every listed value inside the physical range of its config key (core/parameters.h).
void check_list(const TomlTable& table, const std::string& key, const char* parameter,
                const std::vector<double>& values, std::vector<std::string>* warnings) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (std::string rule = check_parameter_value(parameter, values[i], warnings); !rule.empty()) {
      table.fail(key, fmt::format("{}= {}: {}", values.size() > 1 ? fmt::format("[{}] ", i) : "",
                                  format_number(values[i]), rule));
    }
  }
}

// [thresholds.force_ref] = { min, max, points }: the scan.
void read_force_scan(const StudyFile& file, const TomlTable& t, ThresholdsSpec* spec) {
  ThresholdSearch& s = spec->search;
  const toml::table* f = t.subtable("force_ref").table();
  if (f == nullptr) t.fail("force_ref", "missing: { min = .., max = .., points = .. } [N]");
  TomlTable ft(file.path, "thresholds.force_ref", f);
  ft.allow({"min", "max", "points"});
  s.force_min = ft.number("min");
  s.force_max = ft.number("max");
  s.force_points = static_cast<int>(ft.integer_or("points", 126, 3, 100000));
  if (!(s.force_min >= 0)) ft.fail("min", "must be >= 0");
  if (!(s.force_max > s.force_min)) ft.fail("max", "must be > min");
  check_list(ft, "min", "controller.force_ref", {s.force_min}, &spec->warnings);
  check_list(ft, "max", "controller.force_ref", {s.force_max}, &spec->warnings);
}

// The search's keys of [thresholds]: stroke limit, hysteresis candidates, scan, refinement.
void read_search(const StudyFile& file, const TomlTable& t, ThresholdsSpec* spec) {
  ThresholdSearch& s = spec->search;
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
  check_list(t, "hysteresis", "controller.hysteresis", s.hysteresis, &spec->warnings);
  read_force_scan(file, t, spec);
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
}

}  // namespace

ThresholdsSpec read_thresholds(const std::string& path, const Overrides& overrides) {
  return read_thresholds_study(read_study(path, {"thresholds"}, overrides));
}

ThresholdsSpec read_thresholds_study(const StudyFile& file) {
  const toml::table* tt = file.study["thresholds"].as_table();
  if (!tt) throw InputError(file.path + ": [thresholds]: missing table");
  TomlTable t(file.path, "thresholds", tt);
  t.allow(
      {"masses", "speeds", "stroke_limit", "hysteresis", "force_ref", "refine_tolerance", "rtol"});
  if (file.config.drive.kind != DriveKind::kImpact) {
    throw InputError(file.path + ": [test] drive: must be \"impact\" for paa thresholds");
  }
  ThresholdsSpec spec;
  spec.path = file.path;
  spec.config = file.config;
  spec.warnings = file.config.warnings;
  spec.masses = t.numbers("masses");
  spec.speeds = t.numbers("speeds");
  check_list(t, "masses", "test.mass", spec.masses, &spec.warnings);
  check_list(t, "speeds", "test.speed", spec.speeds, &spec.warnings);
  if (static_cast<double>(spec.masses.size()) * static_cast<double>(spec.speeds.size()) > 1e6) {
    t.fail("masses", "masses x speeds is more than 1e6 cells");
  }
  read_search(file, t, &spec);
  return spec;
}

void check_thresholds_work(const ThresholdsSpec& spec, int threads, bool force) {
  const ThresholdSearch& s = spec.search;
  const double df = (s.force_max - s.force_min) / (s.force_points - 1);
  const double refine_steps =
      std::min<double>(kMaxRefineSteps,
                       std::max(0.0, std::log(2 * df / s.refine_tolerance) / std::log(1.618))) +
      2;
  SimulationOptions probe;
  probe.settings.rtol = s.rtol;
  const int n_threads = threads > 0 ? threads : default_threads();
  check_work("paa thresholds",
             static_cast<double>(spec.masses.size() * spec.speeds.size() * s.hysteresis.size()) *
                 (s.force_points + refine_steps),
             time_one_simulation(spec.config, probe), n_threads, force);
}

ThresholdsResult run_thresholds(const ThresholdsSpec& spec, const JobContext& context) {
  ThresholdsResult out;
  out.spec = spec;
  const size_t n_speeds = spec.speeds.size();
  out.cells.resize(spec.masses.size() * n_speeds);
  const long total = static_cast<long>(out.cells.size());
  std::atomic<long> done{0};
  parallel_for(total, static_cast<int>(context.threads), [&](long k) {
    out.cells[k] = find_threshold(spec.config, spec.masses[k / n_speeds], spec.speeds[k % n_speeds],
                                  spec.search);
    context.report("paa thresholds", ++done, total);
  });
  for (const ThresholdCell& c : out.cells) out.simulations += c.simulations;
  return out;
}

}  // namespace paa
