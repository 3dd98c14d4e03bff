// kernel_bench.cpp: Google Benchmark targets of the simulation kernel (issue 2, "What shows
// it"), and the program that writes results/bench.md.
//
//   BM_Impact_Fast / BM_Impact_Cvode      the reference impact (tests/reference_problems.h:
//                                         M 5 kg, v0 5 m/s, F_ref 600 N, dF 10 N, 0.5 MPa)
//   BM_Triangle_Fast / BM_Triangle_Cvode  the two-cycle triangle (0.25 m/s, CTRL 300 N)
//   BM_Rhs_Impact / BM_Rhs_Triangle       one right-hand-side evaluation, calls independent
//                                         (throughput: the "rhs cost")
//   BM_RhsChained_Impact / _Triangle      the same, each call's input depending on the last
//                                         call's output as a Runge-Kutta step's stages do
//                                         (latency: what the integrator pays per evaluation)
//   BM_Impact_Floor / BM_Triangle_Floor   the event loop's floor: the fast path's integrator
//                                         alone on the same right-hand side, scenario and
//                                         rtol, replaying the timed run's restarts (no relay,
//                                         figure monitor, root location or recorder)
//
// Each path runs at the loosest rtol of the grid 1e-3, 3e-4, ..., 1e-11 at which it, and
// every tighter rtol of the grid, puts the figures within kFigureTol = 1e-6 relative
// of a CVODE rtol 1e-10 reference run (impact: dissipated energy, stroke, peak pressure;
// triangle: both peak pressures, the energy of each cycle, and the same valve switch count).
// The rtols are chosen at start-up by the same code in both modes, so the timed runs are the
// runs whose accuracy results/bench.md reports.
//
// Usage:
//   kernel_bench [google benchmark flags]
//   kernel_bench --write-report results/bench.md [google benchmark flags]
//   kernel_bench --profile-runs N [--profile-case Impact|Triangle]
//     no timing: runs the fast run of each case (or of the one named) and its floor N times,
//     in profile_simulate() and profile_floor(), for instruction counts on a busy machine:
//     valgrind --tool=callgrind --toggle-collect='*profile_simulate*' kernel_bench
//     --profile-runs 100 --profile-case Impact (the counts over N are one run's;
//     scripts/callgrind_split.py OUT N splits them by part).
// The report mode adds --benchmark_repetitions=15 and --benchmark_report_aggregates_only
// unless given, and takes the medians.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/io.h"
#include "core/fast_integrator.h"
#include "core/model.h"
#include "core/simulate.h"
#include "core/tables.h"
#include "core/timer.h"
#include "core/trajectory_recorder.h"
#include "tests/reference_problems.h"

namespace {

using paa::IntegratorKind;
using paa::Scenario;
using paa::SimulationOptions;
using paa::SimulationResult;

constexpr double kReferenceRtol = 1e-10;   // CVODE reference of the issue
constexpr double kFigureTol = 1e-6;        // relative, the accuracy target
constexpr double kImpactTarget = 10.0;     // [us] fast path, issue 2
constexpr double kTriangleTarget = 300.0;  // [us] fast path, issue 2

struct Figure {
  std::string name;
  double value;
};

// The figures of a run: impact (dissipated energy, stroke, peak pressure) or triangle
// (peak pressures, energy per cycle, valve switches).
std::vector<Figure> figures_of(const SimulationResult& r) {
  std::vector<Figure> f;
  if (r.impact) {
    // Undefined figures (a failed run) are NaN here: they never meet the accuracy test.
    f.push_back({"dissipated_energy [J]", r.impact_figures.dissipated_energy.value_or(NAN)});
    f.push_back({"stroke_used [m]", r.impact_figures.stroke_used.value_or(NAN)});
    f.push_back({"peak_pressure [Pa]", r.impact_figures.peak_pressure.value_or(NAN)});
  } else {
    f.push_back({"peak_pressure_C [Pa]", r.kinematic_figures.peak_pressure_C.value_or(NAN)});
    f.push_back({"peak_pressure_D [Pa]", r.kinematic_figures.peak_pressure_D.value_or(NAN)});
    const auto& e = r.kinematic_figures.energy_per_cycle;
    for (size_t i = 0; i < e.size(); ++i)
      f.push_back({fmt::format("energy_per_cycle[{}] [J]", i), e[i]});
  }
  f.push_back({"valve_switches", static_cast<double>(r.valve_switches)});
  return f;
}

// Largest relative difference of the figures; infinity when a run failed or differs in kind.
double figure_error(const SimulationResult& a, const SimulationResult& ref) {
  if (!a.ok() || !ref.ok()) return INFINITY;
  const auto fa = figures_of(a), fr = figures_of(ref);
  if (fa.size() != fr.size()) return INFINITY;
  double worst = 0.0;
  for (size_t i = 0; i < fa.size(); ++i) {
    const double d = std::abs(fa[i].value - fr[i].value);
    worst = std::max(worst, fr[i].value != 0.0 ? d / std::abs(fr[i].value) : d);
  }
  return worst;
}

SimulationOptions options(IntegratorKind kind, double rtol) {
  SimulationOptions o;
  o.integrator = kind;
  o.settings.rtol = rtol;
  return o;
}

struct Case {
  std::string name;  // "Impact" or "Triangle"
  Scenario scenario;
  SimulationResult reference;  // CVODE rtol 1e-10
  SimulationResult tight;      // CVODE rtol 1e-12: the reference's own error
};

struct PathChoice {
  double rtol = 0.0;
  std::vector<std::pair<double, double>> scan;  // (rtol, figure error), tight to loose
  SimulationResult result;                      // the run at `rtol`
};

// The event loop's floor (issue 9, item 4): the same Dormand-Prince integrator stepping the
// same right-hand side over the same scenario at the same rtol, with no relay, no figure
// monitor, no root location and no recorder. The valve is neither held closed nor left as the
// run ends: the floor replays the timed run's restarts (their times and discrete states: valve,
// drive segment, friction sign, from Trajectory::restarts) and restarts the integrator there,
// as the run does. Assumption (why): a closed valve would be another problem (the report's
// sealed triangle needs a small fraction of the run's rhs evaluations: most of the run's work
// is in the short valve phases and the restarts of its switches), so its ratio would say
// nothing about this run's. What the floor keeps of the event loop is what any integration of this
// piecewise-smooth problem needs: the stop at each discontinuity, the restart there (one rhs),
// and the step-size proposal each valve state last used (EventLoop::follow_valve).
// What it leaves out: locating the switches (their times are given) and the state change of
// an impact's stop (its velocity is ~0 there anyway); the Model is built once, outside the
// timing (its construction is part of simulate()'s setup, not of the integrator).
struct FloorSchedule {
  std::vector<paa::Restart> restarts;  // the first at the run's start
  double t0 = 0.0, t_end = 0.0;        // [s] the timed run's span
};

// The model's right-hand side in a mode set from outside; no event functions.
class FloorSystem final : public paa::OdeSystem {
 public:
  FloorSystem(const paa::Model& model, const double* y0) : model_(model) {
    model_.state_scales(y0, scale_);
  }
  int size() const override { return model_.size(); }
  int num_events() const override { return 0; }
  bool rhs(double t, const double* y, double* ydot) const override {
    return model_.rhs(t, y, mode, ydot);
  }
  void events(double, const double*, double*) const override {}
  void event_rates(double, const double*, const double*, double*) const override {}
  void scales(double* scale) const override { std::copy(scale_, scale_ + model_.size(), scale); }

  paa::Mode mode;

 private:
  const paa::Model& model_;
  double scale_[16];
};

// One floor run from y0; false when the integrator fails (message in *why).
bool run_floor(const paa::Model& model, const FloorSchedule& s, const double* y0,
               const paa::IntegratorSettings& settings, paa::IntegratorStats* stats,
               std::string* why) {
  FloorSystem sys(model, y0);
  sys.mode = s.restarts.front().mode;
  paa::FastIntegrator integ(sys, settings);
  integ.reset(s.t0, y0);
  double hint[2] = {0.0, 0.0};  // the step proposal each valve state last used
  double y[16];
  for (size_t k = 1; k <= s.restarts.size(); ++k) {
    const double t_next = k < s.restarts.size() ? s.restarts[k].t : s.t_end;
    while (integ.t() < t_next) {
      if (integ.step(t_next) == paa::StepResult::kFailure) {
        *why = integ.failure_reason();
        return false;
      }
    }
    if (k == s.restarts.size()) break;
    const paa::Mode& next = s.restarts[k].mode;
    if (next.valve_open != sys.mode.valve_open) {
      hint[sys.mode.valve_open ? 1 : 0] = integ.step_proposal();
      if (hint[next.valve_open ? 1 : 0] > 0.0)
        integ.set_step_proposal(hint[next.valve_open ? 1 : 0]);
    }
    sys.mode = next;
    std::copy(integ.y(), integ.y() + model.size(), y);
    integ.reset(t_next, y);
  }
  *stats = integ.stats();
  return true;
}

// The loosest grid rtol at which this and every tighter grid rtol meet kFigureTol.
PathChoice choose_rtol(const Case& c, IntegratorKind kind) {
  const std::vector<double> grid = {1e-11, 3e-11, 1e-10, 3e-10, 1e-9, 3e-9, 1e-8, 3e-8, 1e-7,
                                    3e-7,  1e-6,  3e-6,  1e-5,  3e-5, 1e-4, 3e-4, 1e-3};
  PathChoice p;
  for (double rtol : grid) {
    const SimulationResult r = paa::simulate(c.scenario, options(kind, rtol));
    const double e = figure_error(r, c.reference);
    p.scan.emplace_back(rtol, e);
    if (!(e <= kFigureTol)) break;
    p.rtol = rtol;
    p.result = r;
  }
  return p;
}

std::vector<Case> g_cases;
std::map<std::string, PathChoice> g_choice;    // "Impact/fast" -> choice
std::map<std::string, FloorSchedule> g_floor;  // "Impact" -> the fast run's restarts

void bench_simulate(benchmark::State& state, const Scenario* sc, SimulationOptions o) {
  SimulationResult r;
  for (auto _ : state) {
    r = paa::simulate(*sc, o);
    benchmark::DoNotOptimize(r.impact_figures.dissipated_energy);
  }
  if (!r.ok()) state.SkipWithError(r.message.c_str());
  state.counters["rhs_evaluations"] = static_cast<double>(r.stats.rhs_evaluations);
  state.counters["steps"] = static_cast<double>(r.stats.steps);
  state.counters["rejected_steps"] = static_cast<double>(r.stats.rejected_steps);
  state.counters["valve_switches"] = static_cast<double>(r.valve_switches);
  state.counters["event_evaluations"] = static_cast<double>(r.stats.event_evaluations);
  state.counters["restarts"] = static_cast<double>(r.stats.restarts);
  state.counters["rtol"] = o.settings.rtol;
}

// The floor of bench_simulate's run (FloorSchedule): the integrator alone.
void bench_floor(benchmark::State& state, const Scenario* sc, const FloorSchedule* s,
                 SimulationOptions o) {
  const paa::Model model(sc->device, sc->effects, sc->options, sc->drive);
  double y0[16] = {};
  std::string why;
  if (s->restarts.empty() || !model.initial_state(sc->initial, s->t0, y0, &why)) {
    state.SkipWithError(("no floor: " + why).c_str());
    return;
  }
  paa::IntegratorStats stats;
  bool ok = true;
  for (auto _ : state) {
    ok = run_floor(model, *s, y0, o.settings, &stats, &why);
    benchmark::DoNotOptimize(stats.steps);
  }
  if (!ok) state.SkipWithError(why.c_str());
  state.counters["rhs_evaluations"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rejected_steps"] = static_cast<double>(stats.rejected_steps);
  state.counters["restarts"] = static_cast<double>(stats.restarts);
  state.counters["rtol"] = o.settings.rtol;
}

// One right-hand side at a mid-stroke state with the valve open (the common case).
void bench_rhs(benchmark::State& state, const Scenario* sc) {
  const paa::Model model(sc->device, sc->effects, sc->options, sc->drive);
  double y[16] = {}, ydot[16] = {};
  const double t = model.is_impact() ? 0.0 : 0.1;
  model.initial_state({0.6e6, 0.4e6, 300.0, 290.0}, t, y);
  if (model.is_impact()) y[paa::kPosition] = 0.03;
  paa::Mode mode;
  mode.valve_open = true;
  for (auto _ : state) {
    benchmark::DoNotOptimize(y);
    benchmark::DoNotOptimize(model.rhs(t, y, mode, ydot));
    benchmark::ClobberMemory();
  }
}

// The same right-hand side, each call's state perturbed by the last call's derivative (by
// 1e-30 of it: far below rounding, but a true data dependency, as between the stages of a
// Runge-Kutta step): the latency of one evaluation, not the throughput of independent ones.
void bench_rhs_chained(benchmark::State& state, const Scenario* sc) {
  const paa::Model model(sc->device, sc->effects, sc->options, sc->drive);
  double y[16] = {}, y0[16] = {}, ydot[16] = {};
  const double t = model.is_impact() ? 0.0 : 0.1;
  model.initial_state({0.6e6, 0.4e6, 300.0, 290.0}, t, y0);
  if (model.is_impact()) y0[paa::kPosition] = 0.03;
  std::copy(y0, y0 + 16, y);
  paa::Mode mode;
  mode.valve_open = true;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.rhs(t, y, mode, ydot));
    for (int i = 0; i < model.size(); ++i) y[i] = y0[i] + 1e-30 * ydot[i];
  }
}

// --profile-runs: N runs of one case, out of line so that callgrind can collect them alone.
[[gnu::noinline]] void profile_simulate(const Scenario& sc, const SimulationOptions& o, int n) {
  for (int i = 0; i < n; ++i) benchmark::DoNotOptimize(paa::simulate(sc, o).valve_switches);
}

[[gnu::noinline]] void profile_floor(const paa::Model& model, const FloorSchedule& s,
                                     const double* y0, const paa::IntegratorSettings& settings,
                                     int n) {
  paa::IntegratorStats stats;
  std::string why;
  for (int i = 0; i < n; ++i) {
    benchmark::DoNotOptimize(run_floor(model, s, y0, settings, &stats, &why));
  }
}

void profile_runs(int n, const std::string& only) {
  for (const Case& c : g_cases) {
    if (!only.empty() && c.name != only) continue;
    const PathChoice& p = g_choice.at(c.name + "/fast");
    const SimulationOptions o =
        options(IntegratorKind::kFast, p.rtol > 0 ? p.rtol : kReferenceRtol);
    profile_simulate(c.scenario, o, n);
    const FloorSchedule& s = g_floor.at(c.name);
    const paa::Model model(c.scenario.device, c.scenario.effects, c.scenario.options,
                           c.scenario.drive);
    double y0[16] = {};
    if (s.restarts.empty() || !model.initial_state(c.scenario.initial, s.t0, y0)) continue;
    profile_floor(model, s, y0, o.settings, n);
    fmt::print(stderr, "kernel_bench: profiled {} x {} (fast, rtol {:.0e}) and its floor\n", n,
               c.name, o.settings.rtol);
  }
}

void register_benchmarks() {
  for (const Case& c : g_cases) {
    for (IntegratorKind kind : {IntegratorKind::kFast, IntegratorKind::kCvode}) {
      const std::string path = kind == IntegratorKind::kFast ? "Fast" : "Cvode";
      const PathChoice& p = g_choice[c.name + "/" + paa::integrator_name(kind)];
      const double rtol = p.rtol > 0.0 ? p.rtol : kReferenceRtol;
      benchmark::RegisterBenchmark(("BM_" + c.name + "_" + path).c_str(), bench_simulate,
                                   &c.scenario, options(kind, rtol))
          ->Unit(benchmark::kMicrosecond);
      if (kind == IntegratorKind::kFast)
        benchmark::RegisterBenchmark(("BM_" + c.name + "_Floor").c_str(), bench_floor, &c.scenario,
                                     &g_floor.at(c.name), options(kind, rtol))
            ->Unit(benchmark::kMicrosecond);
    }
    benchmark::RegisterBenchmark(("BM_Rhs_" + c.name).c_str(), bench_rhs, &c.scenario)
        ->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark(("BM_RhsChained_" + c.name).c_str(), bench_rhs_chained,
                                 &c.scenario)
        ->Unit(benchmark::kNanosecond);
  }
}

// Captures every run for the report while printing as usual.
class CaptureReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) runs_.push_back(r);
  }
  // Median (or the single run) of one benchmark.
  const Run* find(const std::string& name) const {
    const Run* single = nullptr;
    for (const Run& r : runs_) {
      if (r.run_name.function_name != name) continue;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") return &r;
      if (r.run_type == Run::RT_Iteration) single = &r;
    }
    return single;
  }

 private:
  std::vector<Run> runs_;
};

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return buf;
}

std::string sci(double v) { return std::isfinite(v) ? fmt::format("{:.2e}", v) : "failed"; }

// Throughput (issue 4): independent simulations per second on 1 and 2 threads, each thread
// running its own simulate() calls on the shared const scenario (no locks). The impacts are
// the reference device at the speeds of the default design problem (1 to 5 m/s, M = 3 kg),
// fast path at rtol 1e-7; each thread count runs for at least 2 s of wall time.
std::string throughput_section() {
  std::vector<Scenario> impacts;
  for (int i = 0; i < 9; ++i) {
    Scenario sc = paa::testing::reference_impact();
    sc.drive.impact.mass = 3.0;
    sc.drive.impact.speed = 1.0 + 0.5 * i;
    impacts.push_back(sc);
  }
  const SimulationOptions o = options(IntegratorKind::kFast, 1e-7);
  paa::MarkdownTable table({"threads", "simulations", "wall time [s]", "simulations/s"});
  double rate1 = 0.0, rate2 = 0.0;
  for (int threads : {1, 2}) {
    std::vector<long> counts(threads, 0);
    const paa::Stopwatch clock;
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k) {
      pool.emplace_back([&, k] {
        while (clock.seconds() < 2.0) {
          for (const Scenario& sc : impacts) {
            benchmark::DoNotOptimize(paa::simulate(sc, o).impact_figures.dissipated_energy);
            ++counts[k];
          }
        }
      });
    }
    for (std::thread& t : pool) t.join();
    const double wall = clock.seconds();
    long total = 0;
    for (long c : counts) total += c;
    const double rate = total / wall;
    (threads == 1 ? rate1 : rate2) = rate;
    table.add_row({std::to_string(threads), std::to_string(total), fmt::format("{:.3f}", wall),
                   fmt::format("{:.0f}", rate)});
  }
  return "## Throughput: simulations per second on 1 and 2 threads\n\n"
         "Impacts of the reference device, M = 3 kg at 1, 1.5, ..., 5 m/s (the default design "
         "problem's speeds), fast path at rtol 1e-7, each thread calling simulate() on its own "
         "(the device is shared read-only). The sweep command measures the same on its own "
         "study: results/studies/throughput.md.\n\n" +
         table.str() + fmt::format("\nSpeed-up on 2 threads: {:.2f}.\n", rate2 / rate1);
}

// SciPy's RK45 (scipy.integrate.solve_ivp) on the same two runs at rtol 1e-8: the counts the
// issue (issue 9, item 4) gives; not measured here (no Python in the build).
constexpr double kScipyRhs[2] = {312.0, 4182.0};  // impact, triangle
constexpr double kRatioTarget = 1.5;              // issue 9.4
constexpr double kRejectedTarget = 0.10;          // issue 9.4, triangle

// Issue 9.4: the event loop's cost against the right-hand sides it calls, rejected steps and
// rhs counts against SciPy.
std::string event_loop_section(const CaptureReporter& rep, const double* rhs_ns,
                               const double* chained_ns) {
  std::ostringstream md;
  md << "## The event loop against its right-hand sides (issue 9, item 4)\n\n"
     << "Total time of one run (median CPU time, fast path at the rtol above) over (rhs "
        "evaluations x the cost of one rhs). Two costs of one rhs: BM_Rhs (independent calls: "
        "the throughput, the measure the issue used) and BM_RhsChained (each call depending on "
        "the last, as a Runge-Kutta step's stages do: the latency the integrator pays). Target "
        "at most "
     << kRatioTarget << ".\n\n";
  paa::MarkdownTable t({"run", "time [us]", "rhs evaluations", "ratio (BM_Rhs)",
                        "ratio (BM_RhsChained)", "target met (chained / independent)"});
  for (size_t i = 0; i < g_cases.size(); ++i) {
    const auto* r = rep.find("BM_" + g_cases[i].name + "_Fast");
    if (!r) continue;
    const double rhs_count = r->counters.find("rhs_evaluations")->second.value;
    const double us = r->GetAdjustedCPUTime();
    const double ratio = rhs_ns[i] > 0 ? us * 1e3 / (rhs_count * rhs_ns[i]) : 0.0;
    const double chained = chained_ns[i] > 0 ? us * 1e3 / (rhs_count * chained_ns[i]) : 0.0;
    t.add_row({g_cases[i].name, fmt::format("{:.2f}", us), fmt::format("{:.0f}", rhs_count),
               fmt::format("{:.2f}", ratio), fmt::format("{:.2f}", chained),
               fmt::format("{} / {}", chained <= kRatioTarget ? "yes" : "no",
                           ratio <= kRatioTarget ? "yes" : "no")});
  }
  md << t.str() << "\n";
  paa::MarkdownTable w({"run", "steps", "rejected", "rejected share", "target < 10 %",
                        "rhs evaluations", "rhs at rtol 1e-8", "SciPy RK45 at rtol 1e-8 (issue)"});
  for (size_t i = 0; i < g_cases.size(); ++i) {
    const auto* r = rep.find("BM_" + g_cases[i].name + "_Fast");
    if (!r) continue;
    const double steps = r->counters.find("steps")->second.value;
    const double rejected = r->counters.find("rejected_steps")->second.value;
    const double share = rejected / (steps + rejected);
    const SimulationResult at_1e8 =
        paa::simulate(g_cases[i].scenario, options(IntegratorKind::kFast, 1e-8));
    w.add_row({g_cases[i].name, fmt::format("{:.0f}", steps), fmt::format("{:.0f}", rejected),
               fmt::format("{:.1f} %", 100.0 * share),
               i == 1 ? (share < kRejectedTarget ? "met" : "not met") : "-",
               fmt::format("{:.0f}", r->counters.find("rhs_evaluations")->second.value),
               std::to_string(at_1e8.stats.rhs_evaluations), fmt::format("{:.0f}", kScipyRhs[i])});
  }
  md << w.str() << "\n";

  // The floor: the integrator alone on the same run (FloorSchedule).
  md << "The floor: the same Dormand-Prince integrator stepping the same right-hand side over "
        "the same scenario at the same rtol, alone: no relay, no figure monitor, no root "
        "location, no recorder. It replays the timed run's restarts (their times and discrete "
        "states: the valve, the drive segment, the friction sign) and restarts there, keeping "
        "the step size each valve state last used, as the run does; the valve is neither held "
        "closed nor left as the run ends, since a closed valve is another problem (see the "
        "sealed triangle below). The Model is built once outside the timing. Its ratio is what "
        "the method's own arithmetic (stage combinations, error norm, step control, restarts) "
        "costs per rhs; the difference to the run is what the event loop adds. (BM_Rhs times one "
        "state, valve open at mid-stroke: a ratio below 1 says the run's right-hand sides cost "
        "less on average.)\n\n";
  paa::MarkdownTable f({"run", "time [us]", "rhs evaluations", "steps", "rejected", "restarts",
                        "ratio (BM_Rhs)", "ratio (BM_RhsChained)"});
  std::ostringstream limits;
  for (size_t i = 0; i < g_cases.size(); ++i) {
    const auto* r = rep.find("BM_" + g_cases[i].name + "_Fast");
    const auto* fl = rep.find("BM_" + g_cases[i].name + "_Floor");
    if (!r || !fl || !(rhs_ns[i] > 0) || !(chained_ns[i] > 0)) continue;
    auto counter = [](const CaptureReporter::Run* run, const char* k) {
      const auto it = run->counters.find(k);
      return it == run->counters.end() ? 0.0 : it->second.value;
    };
    for (const CaptureReporter::Run* run : {r, fl}) {
      const double us = run->GetAdjustedCPUTime(), rhs_count = counter(run, "rhs_evaluations");
      f.add_row({g_cases[i].name + (run == fl ? " floor" : " run"), fmt::format("{:.2f}", us),
                 fmt::format("{:.0f}", rhs_count), fmt::format("{:.0f}", counter(run, "steps")),
                 fmt::format("{:.0f}", counter(run, "rejected_steps")),
                 fmt::format("{:.0f}", counter(run, "restarts")),
                 fmt::format("{:.2f}", us * 1e3 / (rhs_count * rhs_ns[i])),
                 fmt::format("{:.2f}", us * 1e3 / (rhs_count * chained_ns[i]))});
    }
    const double run_us = r->GetAdjustedCPUTime(), floor_us = fl->GetAdjustedCPUTime();
    const double floor_rhs = counter(fl, "rhs_evaluations");
    const double attempts = counter(fl, "steps") + counter(fl, "rejected_steps");
    const double steps = counter(r, "steps"), restarts = counter(r, "restarts");
    const double events = counter(r, "event_evaluations");
    // The floor's time beyond its rhs (at the independent-call cost), per attempted step.
    const double method_ns = (floor_us * 1e3 - floor_rhs * rhs_ns[i]) / attempts;
    limits << fmt::format(
        "- {}: the integrator alone takes {:.2f} us for {:.0f} rhs evaluations (ratio {:.2f} / "
        "{:.2f}); beyond its rhs, {:.0f} ns per attempted step ({:.1f} rhs at {:.1f} ns): six "
        "stage combinations, the error norm, the step controller's log and exp. The event loop "
        "adds {:.2f} us ({:.0f} % of the run, {:.0f} ns per accepted step, {:.1f} rhs): the "
        "event functions and their rates at each step's end and each restart and the root "
        "searches ({:.0f} event evaluations over {:.0f} steps and {:.0f} restarts), the figure "
        "monitor's peaks at each step's end, the relay and the setup of simulate() (the "
        "Model).\n",
        g_cases[i].name, floor_us, floor_rhs, floor_us * 1e3 / (floor_rhs * rhs_ns[i]),
        floor_us * 1e3 / (floor_rhs * chained_ns[i]), method_ns, method_ns / rhs_ns[i], rhs_ns[i],
        run_us - floor_us, 100.0 * (run_us - floor_us) / run_us, (run_us - floor_us) * 1e3 / steps,
        (run_us - floor_us) * 1e3 / steps / rhs_ns[i], events, steps, restarts);
  }
  md << f.str() << "\n"
     << "What limits the ratio (ratios on BM_Rhs / BM_RhsChained):\n\n"
     << limits.str() << "\n"
     << "The SciPy counts are the issue's (RK45 of scipy.integrate.solve_ivp on the same model "
        "at rtol 1e-8), not measured here. The fast path's own accuracy at its rtol is in the "
        "tables above (every figure within 1e-6 of CVODE at rtol 1e-10).\n\n";
  return md.str();
}

std::string write_report(const CaptureReporter& rep, const std::string& command,
                         const std::string& load_before) {
  std::ostringstream md;
  md << "# Kernel benchmarks\n\n"
     << "Written by `" << command << "` (bench/kernel_bench.cpp); do not edit by hand.\n\n"
     << "## Machine\n\n";
  paa::MarkdownTable machine({"item", "value"});
  machine.add_row({"CPU", cpu_model()});
  machine.add_row({"cores", std::to_string(std::thread::hardware_concurrency())});
  machine.add_row({"compiler", std::string("GCC-compatible ") + __VERSION__});
  machine.add_row({"date", utc_now()});
  machine.add_row(
      {"load average before / after (1, 5, 15 min)", load_before + " / " + load_average()});
  md << machine.str() << "\n"
     << "Each benchmark runs on one thread; the times are medians over the repetitions "
        "(Google Benchmark). The machine is shared: the load average above says how busy it "
        "was.\n\n";

  md << "## Tolerances\n\n"
     << "Each path runs at the loosest rtol of the grid (1e-11, 3e-11, ..., 1e-3) at which it "
        "and every tighter grid value keep every figure within "
     << sci(kFigureTol)
     << " relative of a CVODE rtol 1e-10 reference run (impact: dissipated energy, stroke, "
        "peak pressure; triangle: both peak pressures, energy of each cycle; both: the same "
        "number of valve switches). The scan (largest relative figure error at each rtol, from "
        "tight to loose, up to the first that fails):\n\n";
  paa::MarkdownTable scan({"case", "path", "chosen rtol", "scan: rtol -> error"});
  for (const Case& c : g_cases) {
    for (const char* path : {"fast", "cvode"}) {
      const PathChoice& p = g_choice.at(c.name + "/" + path);
      std::string s;
      for (const auto& [rtol, e] : p.scan) s += fmt::format("{:.0e} -> {}; ", rtol, sci(e));
      scan.add_row({c.name, path, p.rtol > 0 ? fmt::format("{:.0e}", p.rtol) : "none met", s});
    }
  }
  md << scan.str() << "\n";
  md << "The reference's own error (largest relative figure difference between CVODE at rtol "
        "1e-10 and at rtol 1e-12), which bounds what the scan can resolve:\n\n";
  paa::MarkdownTable own({"case", "CVODE 1e-10 vs 1e-12"});
  for (const Case& c : g_cases) own.add_row({c.name, sci(figure_error(c.reference, c.tight))});
  md << own.str() << "\n";

  md << "## Times and work\n\n";
  paa::MarkdownTable times({"benchmark", "rtol", "median real time [us]", "median CPU time [us]",
                            "rhs evaluations", "steps", "rejected steps", "valve switches"});
  double rhs_ns[2] = {0, 0}, chained_ns[2] = {0, 0};
  for (size_t i = 0; i < g_cases.size(); ++i) {
    if (const auto* r = rep.find("BM_Rhs_" + g_cases[i].name)) rhs_ns[i] = r->GetAdjustedCPUTime();
    if (const auto* r = rep.find("BM_RhsChained_" + g_cases[i].name))
      chained_ns[i] = r->GetAdjustedCPUTime();
  }
  std::map<std::string, double> median_us;
  for (const Case& c : g_cases) {
    for (const char* path : {"Fast", "Cvode"}) {
      const std::string name = "BM_" + c.name + "_" + path;
      const auto* r = rep.find(name);
      if (!r) continue;
      auto counter = [&](const char* k) {
        const auto it = r->counters.find(k);
        return it == r->counters.end() ? 0.0 : it->second.value;
      };
      median_us[name] = r->GetAdjustedCPUTime();
      times.add_row({name, fmt::format("{:.0e}", counter("rtol")),
                     fmt::format("{:.2f}", r->GetAdjustedRealTime()),
                     fmt::format("{:.2f}", r->GetAdjustedCPUTime()),
                     fmt::format("{:.0f}", counter("rhs_evaluations")),
                     fmt::format("{:.0f}", counter("steps")),
                     fmt::format("{:.0f}", counter("rejected_steps")),
                     fmt::format("{:.0f}", counter("valve_switches"))});
    }
  }
  md << times.str() << "\n";
  paa::MarkdownTable rhs({"benchmark", "median CPU time per rhs [ns]"});
  for (size_t i = 0; i < g_cases.size(); ++i) {
    rhs.add_row({"BM_Rhs_" + g_cases[i].name, fmt::format("{:.1f}", rhs_ns[i])});
    rhs.add_row({"BM_RhsChained_" + g_cases[i].name, fmt::format("{:.1f}", chained_ns[i])});
  }
  md << rhs.str() << "\n";
  md << event_loop_section(rep, rhs_ns, chained_ns);

  md << "## Accuracy against CVODE at rtol 1e-10\n\n"
     << "Relative error of each figure of the timed run (at the rtol above) against the "
        "reference run.\n\n";
  paa::MarkdownTable acc(
      {"case", "figure", "reference", "fast", "fast rel. error", "cvode", "cvode rel. error"});
  for (const Case& c : g_cases) {
    const auto fr = figures_of(c.reference);
    const auto ff = figures_of(g_choice.at(c.name + "/fast").result);
    const auto fc = figures_of(g_choice.at(c.name + "/cvode").result);
    for (size_t i = 0; i < fr.size(); ++i) {
      auto err = [&](const std::vector<Figure>& f) {
        if (f.size() != fr.size()) return std::string("n/a");
        const double d = std::abs(f[i].value - fr[i].value);
        return sci(fr[i].value != 0 ? d / std::abs(fr[i].value) : d);
      };
      auto val = [&](const std::vector<Figure>& f) {
        return f.size() == fr.size() ? fmt::format("{:.10g}", f[i].value) : std::string("n/a");
      };
      acc.add_row({c.name, fr[i].name, fmt::format("{:.10g}", fr[i].value), val(ff), err(ff),
                   val(fc), err(fc)});
    }
  }
  md << acc.str() << "\n";

  md << "## Targets of issue 2 (fast path, one core, figures within 1e-6 of the reference)\n\n";
  md << "Measured as the median CPU time of the benchmark thread (on a shared machine the real "
        "time also counts the time other processes hold the core).\n\n";
  paa::MarkdownTable targets({"target", "median CPU time [us]", "accuracy met", "status"});
  auto target_row = [&](const std::string& name, const std::string& case_name, double limit) {
    const auto it = median_us.find(name);
    const PathChoice& p = g_choice.at(case_name + "/fast");
    const bool accurate = p.rtol > 0.0;
    if (it == median_us.end()) {
      targets.add_row({fmt::format("{} < {:.0f} us", name, limit), "not run",
                       accurate ? "yes" : "no", "not met"});
      return;
    }
    const bool met = accurate && it->second < limit;
    targets.add_row({fmt::format("{} < {:.0f} us", name, limit), fmt::format("{:.2f}", it->second),
                     accurate ? "yes" : "no", met ? "met" : "not met"});
  };
  target_row("BM_Impact_Fast", "Impact", kImpactTarget);
  target_row("BM_Triangle_Fast", "Triangle", kTriangleTarget);
  md << targets.str() << "\n";

  md << "## What limits it\n\n";
  for (size_t i = 0; i < g_cases.size(); ++i) {
    const std::string name = "BM_" + g_cases[i].name + "_Fast";
    const auto* r = rep.find(name);
    if (!r || rhs_ns[i] <= 0) continue;
    const double rhs_count = r->counters.find("rhs_evaluations")->second.value;
    const double rhs_us = rhs_count * rhs_ns[i] * 1e-3;
    md << fmt::format(
        "- {}: {:.0f} rhs evaluations x {:.1f} ns = {:.2f} us of {:.2f} us ({:.0f} %); the rest "
        "is the Runge-Kutta arithmetic and step control of each attempt, the event functions "
        "and their rates at each step's end, the figure monitor's peaks, root location and the "
        "restarts at valve switches.\n",
        name, rhs_count, rhs_ns[i], rhs_us, r->GetAdjustedCPUTime(),
        100.0 * rhs_us / r->GetAdjustedCPUTime());
    const double steps = r->counters.find("steps")->second.value;
    const double rejected = r->counters.find("rejected_steps")->second.value;
    md << fmt::format("  {:.0f} of {:.0f} attempted steps were rejected ({:.0f} %).\n", rejected,
                      steps + rejected, 100.0 * rejected / (steps + rejected));
  }
  {
    // The reversals of the triangle alone: the same drive with a sealed device (no events).
    Scenario sealed = paa::testing::reference_triangle();
    sealed.device.valve_area = 0.0;
    const double rtol = g_choice.at("Triangle/fast").rtol;
    const SimulationResult r =
        paa::simulate(sealed, options(IntegratorKind::kFast, rtol > 0 ? rtol : kReferenceRtol));
    md << fmt::format(
        "- The triangle's 3 reversals alone (same drive, sealed device, fast path at the same "
        "rtol): {} steps and {} rejected steps, {} rhs evaluations.\n",
        r.stats.steps, r.stats.rejected_steps, r.stats.rhs_evaluations);
  }
  md << "\n" << throughput_section();
  return md.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string report_path;
  int profile_n = 0;
  std::string profile_case;
  std::vector<char*> args;
  std::string command = "kernel_bench";
  bool has_reps = false, has_aggr = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (i > 0) command += " " + a;
    if (a == "--write-report" && i + 1 < argc) {
      report_path = argv[++i];
      command += std::string(" ") + argv[i];
      continue;
    }
    if (a == "--profile-runs" && i + 1 < argc) {
      profile_n = std::max(1, std::atoi(argv[++i]));
      continue;
    }
    if (a == "--profile-case" && i + 1 < argc) {
      profile_case = argv[++i];
      continue;
    }
    if (a.rfind("--benchmark_repetitions", 0) == 0) has_reps = true;
    if (a.rfind("--benchmark_report_aggregates_only", 0) == 0) has_aggr = true;
    args.push_back(argv[i]);
  }
  std::string reps = "--benchmark_repetitions=15", aggr = "--benchmark_report_aggregates_only=true";
  if (!report_path.empty()) {
    if (!has_reps) args.push_back(reps.data());
    if (!has_aggr) args.push_back(aggr.data());
  }
  const std::string load_before = load_average();

  g_cases.push_back({"Impact", paa::testing::reference_impact(), {}, {}});
  g_cases.push_back({"Triangle", paa::testing::reference_triangle(), {}, {}});
  for (Case& c : g_cases) {
    c.reference = paa::simulate(c.scenario, options(IntegratorKind::kCvode, kReferenceRtol));
    if (!c.reference.ok()) {
      fmt::print(stderr, "kernel_bench: the CVODE reference of {} failed: {}\n", c.name,
                 c.reference.message);
      return 1;
    }
    c.tight = paa::simulate(c.scenario, options(IntegratorKind::kCvode, 1e-12));
    for (IntegratorKind kind : {IntegratorKind::kFast, IntegratorKind::kCvode}) {
      PathChoice p = choose_rtol(c, kind);
      fmt::print(stderr,
                 "kernel_bench: {} {}: rtol {:.0e} (figures within {:.0e} of CVODE 1e-10)\n",
                 c.name, paa::integrator_name(kind), p.rtol, kFigureTol);
      g_choice[c.name + "/" + paa::integrator_name(kind)] = std::move(p);
    }
    // The floor's schedule: the restarts of the fast run at its chosen rtol.
    const PathChoice& fast = g_choice.at(c.name + "/fast");
    paa::Trajectory traj;
    const SimulationResult r = paa::simulate(
        c.scenario, options(IntegratorKind::kFast, fast.rtol > 0 ? fast.rtol : kReferenceRtol),
        &traj);
    g_floor[c.name] = {traj.restarts, r.t_start, r.t_end};
  }
  if (profile_n > 0) {
    profile_runs(profile_n, profile_case);
    return 0;
  }
  register_benchmarks();

  int bargc = static_cast<int>(args.size());
  benchmark::Initialize(&bargc, args.data());
  if (benchmark::ReportUnrecognizedArguments(bargc, args.data())) return 1;
  CaptureReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  if (!report_path.empty()) {
    paa::write_file_atomic(report_path, write_report(reporter, command, load_before));
    fmt::print(stderr, "kernel_bench: wrote {}\n", report_path);
  }
  return 0;
}
