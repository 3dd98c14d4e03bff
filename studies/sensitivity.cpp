// sensitivity.cpp: the sensitivity job (studies/sensitivity.h): the study file read and
// checked whole, then the local and global tables computed. Nothing here writes a file.
#include "studies/sensitivity.h"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <functional>

#include "core/check.h"
#include "core/parallel.h"
#include "core/parameters.h"
#include "core/simulate.h"
#include "core/text.h"
#include "core/toml_reader.h"
#include "studies/study_file.h"
#include "studies/work_estimate.h"

namespace paa {

const SensitivityParameter kLocalParameters[9] = {
    SensitivityParameter::kVolumeC0,        SensitivityParameter::kVolumeD0,
    SensitivityParameter::kInitialPressure, SensitivityParameter::kValveArea,
    SensitivityParameter::kDischarge,       SensitivityParameter::kFriction,
    SensitivityParameter::kHeatTransfer,    SensitivityParameter::kForceRef,
    SensitivityParameter::kHysteresis};

const char* const kSensitivityFigures[3] = {"stroke_used", "peak_deceleration",
                                            "absorbed_fraction"};

namespace {

constexpr int kNumLocal = static_cast<int>(std::size(kLocalParameters));
constexpr size_t kNumFigures = std::size(kSensitivityFigures);

// A figure of a run; std::nullopt where core/figures.h leaves it undefined.
using FigureFn = std::function<std::optional<double>(const SimulationResult&)>;

// The impact figures, as kSensitivityFigures names them.
std::optional<double> impact_figure(const SimulationResult& r, size_t f) {
  switch (f) {
    case 0:
      return r.impact_figures.stroke_used;
    case 1:
      return r.impact_figures.peak_deceleration;
    case 2:
      return r.impact_figures.absorbed_fraction;
  }
  PAA_CHECK(false, "impact figure index out of range");
  return std::nullopt;
}

std::optional<double> mean_energy(const SimulationResult& r) {
  const std::vector<double>& e = r.kinematic_figures.energy_per_cycle;
  if (e.empty()) return std::nullopt;
  double s = 0;
  for (double v : e) s += v;
  return s / e.size();
}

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

// [sensitivity.kinematic]: the sine of the kinematic tests.
SineDrive read_sine(const StudyFile& file, const TomlTable& t, std::vector<std::string>* warnings) {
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
  if (std::string rule = check_parameter_value("test.amplitude", sine.amplitude, warnings);
      !rule.empty()) {
    kt.fail_value("amplitude", format_number(sine.amplitude), rule);
  }
  if (std::string rule = check_parameter_value("test.frequency", sine.frequency, warnings);
      !rule.empty()) {
    kt.fail_value("frequency", format_number(sine.frequency), rule);
  }
  return sine;
}

// One [[sensitivity.global.parameter]]: a registry key whose range keeps the config's rules.
SensitivityRange read_range(const StudyFile& file, const toml::table* table, size_t index,
                            std::vector<std::string>* warnings) {
  TomlTable p(file.path, fmt::format("sensitivity.global.parameter #{}", index + 1), table);
  p.allow({"name", "min", "max"});
  SensitivityRange r{p.string_or("name", ""), p.number("min"), p.number("max")};
  if (r.name.empty()) p.fail("name", "missing (required key)");
  if (!(r.max > r.min)) p.fail("max", "must be > min");
  for (double v : {r.min, r.max}) {
    Config c = file.config;
    try {
      set_parameter(&c, r.name, v);
    } catch (const InputError& e) {
      p.fail("name", e.what());
    }
    if (std::string rule = check_parameter_value(r.name, v, warnings); !rule.empty()) {
      p.fail_value(v == r.min ? "min" : "max", format_number(v), rule);
    }
    if (std::string b = check_config(c); !b.empty()) {
      p.fail("min/max",
             fmt::format("{} = {} breaks a config rule: {}", r.name, format_number(v), b));
    }
  }
  return r;
}

// [sensitivity.global], read and checked whole before any work (nothing is computed or
// written for a study whose global table is wrong).
void read_global(const StudyFile& file, const TomlTable& t, SensitivitySpec* spec) {
  const toml::table* gt = t.subtable("global").table();
  if (gt == nullptr) return;
  spec->global = true;
  TomlTable g(file.path, "sensitivity.global", gt);
  g.allow({"seed", "rtol", "morris_trajectories", "morris_levels", "sobol_samples", "bootstrap",
           "parameter"});
  const uint64_t seed = static_cast<uint64_t>(g.integer_or("seed", 1, 0, INT64_MAX));
  spec->global_rtol = g.number_or("rtol", 1e-8);
  if (!(spec->global_rtol >= 1e-13 && spec->global_rtol <= 1e-3))
    g.fail("rtol", "must be in [1e-13, 1e-3]");
  MorrisOptions& mo = spec->morris;
  mo.trajectories = static_cast<int>(g.integer_or("morris_trajectories", 20, 2, 100000));
  mo.levels = static_cast<int>(g.integer_or("morris_levels", 4, 2, 100));
  if (mo.levels % 2) g.fail("morris_levels", "must be even");
  mo.seed = seed;
  SaltelliOptions& so = spec->saltelli;
  so.base_samples = static_cast<int>(g.integer_or("sobol_samples", 256, 2, 100'000'000));
  so.bootstrap = static_cast<int>(g.integer_or("bootstrap", 200, 0, 100000));
  so.seed = seed + 1;
  // The interval of Morris mu*: as many resamples as the Sobol intervals, its own seed.
  spec->morris_bootstrap = MorrisBootstrap{so.bootstrap, so.confidence, seed + 2};
  const toml::array* pa = g.array_of_tables("parameter");
  if (!pa || pa->empty()) g.fail("parameter", "missing: [[sensitivity.global.parameter]]");
  for (size_t i = 0; i < pa->size(); ++i)
    spec->ranges.push_back(read_range(file, pa->get(i)->as_table(), i, &spec->warnings));
  // The designs are held in memory: N (k + 2) rows of k numbers.
  const double k = static_cast<double>(spec->ranges.size());
  const double runs = mo.trajectories * (k + 1) + so.base_samples * (k + 2);
  if (runs > 1e8) {
    g.fail("sobol_samples", fmt::format("{} Morris and Sobol runs: at most 1e8 (the designs "
                                        "are kept in memory)",
                                        runs));
  }
}

// Local, impact: central differences of every figure in every parameter.
void local_impact(const SensitivitySpec& spec, const JobContext& context,
                  const SimulationOptions& opt, SensitivityResult* out) {
  const SimulationResult r0 = simulate(out->base, opt);
  if (!r0.ok()) {
    throw InputError(spec.path + ": the design point fails to simulate: " + r0.message);
  }
  out->impact_switches = r0.valve_switches;
  out->impact.assign(kNumLocal, std::vector<LocalEntry>(kNumFigures));
  parallel_for(kNumLocal * static_cast<long>(kNumFigures), static_cast<int>(context.threads),
               [&](long k) {
                 const size_t f = k % kNumFigures;
                 out->impact[k / kNumFigures][f] = local_fd(
                     out->base, kLocalParameters[k / kNumFigures],
                     [f](const SimulationResult& r) { return impact_figure(r, f); },
                     spec.relative_step, opt, r0);
               });
}

// Local, kinematic sine with the valve held open: CVODES against central differences.
void kinematic_open(const SensitivitySpec& spec, const SimulationOptions& opt,
                    SensitivityResult* out) {
  Scenario kin_open = out->relay_scenario;
  kin_open.valve_replay = ValveSchedule{{0.0}, {1}};
  out->kinematic = kinematic_sensitivity(kin_open, true, spec.rtol);
  const KinematicSensitivity& ks = out->kinematic;
  if (!ks.ok) return;
  const int nc = static_cast<int>(ks.energy_per_cycle.size());
  double e_mean = 0;
  for (double e : ks.energy_per_cycle) e_mean += e / nc;
  out->kinematic_energy = e_mean;
  SimulationOptions kopt = opt;
  kopt.integrator = IntegratorKind::kCvode;
  const SimulationResult k0 = simulate(kin_open, kopt);
  for (int j = 0; j < kNumSmoothParameters; ++j) {
    KinematicOpenRow row;
    row.parameter = static_cast<SensitivityParameter>(j);
    row.value = parameter_value(kin_open, row.parameter);
    double d = 0;
    for (int c = 0; c < nc; ++c) d += ks.d_energy[c][j] / nc;
    row.cvodes = d * ks.parameter_values[j] / e_mean;
    row.fd = local_fd(kin_open, row.parameter, mean_energy, spec.relative_step, kopt, k0);
    out->kinematic_rows.push_back(row);
  }
}

// Local, kinematic sine with the relay: central differences.
void kinematic_relay(const SensitivitySpec& spec, const JobContext& context,
                     const SimulationOptions& opt, SensitivityResult* out) {
  const Scenario& kin = out->relay_scenario;
  const SimulationResult k0 = simulate(kin, opt);
  out->relay_switches = k0.valve_switches;
  out->relay.assign(kNumLocal, LocalEntry{});
  parallel_for(kNumLocal, static_cast<int>(context.threads), [&](long i) {
    out->relay[i] = local_fd(kin, kLocalParameters[i], mean_energy, spec.relative_step, opt, k0);
  });
}

// The impact figures at every row of a unit design; failures: per figure, the runs that failed
// or leave it undefined (core/figures.h: a bottomed-out impact has a stroke but no peak
// deceleration or absorbed fraction).
void evaluate_design(const SensitivitySpec& spec, const JobContext& context,
                     const std::string& stage, const UnitDesign& d,
                     std::vector<std::vector<double>>* y, std::vector<long>* failures) {
  SimulationOptions gopt;
  gopt.settings.rtol = spec.global_rtol;
  const int k = static_cast<int>(spec.ranges.size());
  y->assign(kNumFigures, std::vector<double>(d.size(), 0.0));
  std::vector<std::vector<char>> failed(kNumFigures, std::vector<char>(d.size(), 0));
  std::atomic<long> done{0};
  const long total = static_cast<long>(d.size());
  parallel_for(total, static_cast<int>(context.threads), [&](long i) {
    Config c = spec.config;
    for (int j = 0; j < k; ++j) {
      const SensitivityRange& r = spec.ranges[j];
      set_parameter(&c, r.name, r.min + (r.max - r.min) * d[i][j]);
    }
    const SimulationResult r = simulate(make_scenario(c), gopt);
    for (size_t f = 0; f < kNumFigures; ++f) {
      const std::optional<double> v = impact_figure(r, f);
      failed[f][i] = !r.ok() || !v;
      (*y)[f][i] = v.value_or(0.0);
    }
    context.report(stage, ++done, total);
  });
  failures->assign(kNumFigures, 0);
  for (size_t f = 0; f < kNumFigures; ++f)
    for (char x : failed[f]) (*failures)[f] += x;
}

// Global: Morris and Sobol indices of every figure that every run has.
void global_indices(const SensitivitySpec& spec, const JobContext& context,
                    SensitivityResult* out) {
  const int k = static_cast<int>(spec.ranges.size());
  const UnitDesign md_design = morris_design(k, spec.morris);
  const UnitDesign sd_design = saltelli_design(k, spec.saltelli);
  out->morris_runs = md_design.size();
  out->sobol_runs = sd_design.size();
  std::vector<std::vector<double>> ym, ys;
  evaluate_design(spec, context, "paa sensitivity (global, Morris)", md_design, &ym,
                  &out->morris_failures);
  evaluate_design(spec, context, "paa sensitivity (global, Sobol)", sd_design, &ys,
                  &out->sobol_failures);
  out->morris.resize(kNumFigures);
  out->sobol.resize(kNumFigures);
  for (size_t f = 0; f < kNumFigures; ++f) {
    if (out->morris_failures[f] == 0)
      out->morris[f] = morris_indices(md_design, ym[f], k, spec.morris_bootstrap);
    if (out->sobol_failures[f] == 0) out->sobol[f] = sobol_indices(ys[f], k, spec.saltelli);
  }
}

}  // namespace

SensitivitySpec read_sensitivity(const std::string& path, const Overrides& overrides) {
  return read_sensitivity_study(read_study(path, {"sensitivity"}, overrides));
}

SensitivitySpec read_sensitivity_study(const StudyFile& file) {
  const toml::table* st = file.study["sensitivity"].as_table();
  if (!st) throw InputError(file.path + ": [sensitivity]: missing table");
  if (file.config.drive.kind != DriveKind::kImpact) {
    throw InputError(file.path + ": [test] drive: must be \"impact\" (the design point)");
  }
  SensitivitySpec spec;
  spec.path = file.path;
  spec.config = file.config;
  spec.warnings = file.config.warnings;
  TomlTable t(file.path, "sensitivity", st);
  t.allow({"rtol", "relative_step", "kinematic", "global"});
  spec.rtol = t.number_or("rtol", 1e-10);
  if (!(spec.rtol >= 1e-13 && spec.rtol <= 1e-4)) t.fail("rtol", "must be in [1e-13, 1e-4]");
  spec.relative_step = t.number_or("relative_step", 1e-3);
  if (!(spec.relative_step > 0 && spec.relative_step <= 0.1))
    t.fail("relative_step", "must be in (0, 0.1]");
  spec.sine = read_sine(file, t, &spec.warnings);
  read_global(file, t, &spec);
  return spec;
}

void check_sensitivity_work(const SensitivitySpec& spec, int threads, bool force) {
  // The local differences (about 3 x 9 x 3 runs at rtol) and the global designs at their rtol.
  SimulationOptions probe;
  probe.settings.rtol = spec.rtol;
  const int n_threads = threads > 0 ? threads : default_threads();
  const double local_runs = 3.0 * 9 * 3 + 30;
  double global_runs = 0;
  if (spec.global) {
    const double k = static_cast<double>(spec.ranges.size());
    global_runs = spec.morris.trajectories * (k + 1) + spec.saltelli.base_samples * (k + 2);
  }
  check_work("paa sensitivity", local_runs + global_runs, time_one_simulation(spec.config, probe),
             n_threads, force);
}

SensitivityResult run_sensitivity(const SensitivitySpec& spec, const JobContext& context) {
  SensitivityResult out;
  out.spec = spec;
  out.base = make_scenario(spec.config);
  SimulationOptions opt;
  opt.settings.rtol = spec.rtol;
  local_impact(spec, context, opt, &out);
  out.relay_scenario = out.base;
  out.relay_scenario.drive = DriveSpec{};
  out.relay_scenario.drive.kind = DriveKind::kSine;
  out.relay_scenario.drive.sine = spec.sine;
  kinematic_open(spec, opt, &out);
  kinematic_relay(spec, context, opt, &out);
  if (spec.global) global_indices(spec, context, &out);
  return out;
}

}  // namespace paa
