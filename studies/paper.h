// paper.h: `paa paper [--out results/paper]`, the experiments of the paper (Mikulowski,
// Wiszowaty, Figures 9 to 12) reproduced on the MODEL.md baseline device.
//
//   Figure 9   sine, peak speed 0.5 m/s, amplitude 0.04 m, p_init 0.5 MPa, CTRL 300 N:
//              constant-polytropic model (n = 1 and n = kappa' = 1 + R/c_v) against the
//              energy model (MODEL.md 2).
//   Figure 10  sine at 0.25 and 0.5 m/s peak speed (energy model), amplitude 0.04 m,
//              p_init 0.5 MPa, CTRL 300 N (assumed: the same setting as Figure 9).
//   Figure 11  triangle at 0.25 m/s, amplitude 0.04 m (z from 0 to 0.08 m and back),
//              p_init 0.3 MPa, CTRL 100, 200, 300, 400, 500 N.
//   Figure 12  as Figure 11 with p_init 0.5 MPa.
// Every test: 2 cycles, dF = 10 N, ideal relay (no sample period, no delay), the default
// device (MODEL.md 1: A_v = 3e-6 m^2 and f_f = 15 N assumed), absolute pressures (MODEL.md 1).
// Sine frequencies follow MODEL.md 7: amplitude and speed kept, f = v / (2 pi a).
// Each test runs on the fast path at rtol 1e-9 (the reported figures) and again on CVODE at
// rtol 1e-9 (a cross-check: the largest relative difference of the figures is reported).
//
// Written (app/paper_report.h) in DIR: NAME.csv per test (timeseries_csv, `points` samples),
// figN_time.png, figN_loops.png, figN_pressures.png per figure, figures.md (table + how MODEL.md
// 7 was read) and figures.json (the same numbers, machine-readable). SI units in the files.
#pragma once

#include <string>
#include <vector>

#include "core/simulate.h"
#include "studies/job_context.h"

namespace paa {

constexpr int kPaperCycles = 2;  // [-] cycles per test (the paper shows a few; 2 suffice)

struct PaperTest {
  std::string name;                    // file stem, e.g. "fig11_ctrl300"
  int figure = 0;                      // 9, 10, 11 or 12
  DriveKind drive = DriveKind::kSine;  // kSine or kTriangle
  double amplitude = 0.04;   // [m] sine: a of a (1 - cos 2 pi f t); triangle: half the travel
  double speed = 0.5;        // [m/s] sine: peak speed 2 pi f a; triangle: constant speed
  int cycles = 2;            // [-]
  double p_init = 0.5e6;     // [Pa] absolute, both chambers
  double force_ref = 300.0;  // [N] CTRL
  double hysteresis = 10.0;  // [N] dF (assumed, MODEL.md 5)
  GasModel gas_model = GasModel::kEnergy;
  double polytropic_exponent = 0.0;  // [-] n, polytropic model only
  std::string model_label;           // "energy", "polytropic n=1", ...
  // [Hz] sine frequency f = v / (2 pi a) (MODEL.md 7); triangle: 1 / period = v / (4 a).
  double frequency() const;
};

// The paper's tests in a fixed order (Figure 9, 10, 11, 12).
std::vector<PaperTest> paper_tests();

// The scenario of one test (default device, energy or polytropic model).
Scenario paper_scenario(const PaperTest& test);

// One test on one path at `rtol`; the trajectory (optional) gets `points` samples.
SimulationResult run_paper_test(const PaperTest& test, IntegratorKind integrator, double rtol,
                                Trajectory* trajectory = nullptr, long points = 2000);

// The figures of a result compared in the cross-check and the regression test: peak_force,
// min_force, peak_pressure_C, peak_pressure_D, energy_cycle_1..N, valve_switches.
std::vector<std::pair<std::string, double>> paper_figures(const SimulationResult& result);

// The largest relative difference |a - b| / |b| over paper_figures (b the reference), and
// the figure where it occurs. Figures of different sets (a failed run) give +infinity.
double max_relative_difference(const SimulationResult& a, const SimulationResult& b,
                               std::string* worst_figure = nullptr);

// One line of figures.md's "What the paper states beside what we ran" (and figures.json's
// paper_states): a test condition the paper states (as MODEL.md reports it), what the
// reproduction ran, and why they differ. The paper's plotted values are not in the project's
// sources: no line holds a value of its curves.
struct PaperStatement {
  std::string figures, quantity, paper, ours, why;
};
std::vector<PaperStatement> paper_statements();

// The job (issue 10): run_paper(spec, context) -> PaperResult (no file, no stderr; progress
// per test as stage "paa paper"); what is written of it is app/paper_report.h, the command
// `paa paper` app/paper_command.cpp.
struct PaperSpec {
  double rtol = 1e-9;       // [-] both paths
  long points = 2000;       // trajectory samples per test CSV
  bool cross_check = true;  // re-run each test on CVODE
};
// Throws std::invalid_argument naming --rtol or --points and the rule.
void check_paper_spec(const PaperSpec& spec);

struct PaperOutcome {
  PaperTest test;
  SimulationResult fast, cvode;          // cvode: only with the cross-check
  Trajectory trajectory;                 // of the fast run, spec.points samples
  double fast_time = 0, cvode_time = 0;  // [s] wall time
  double max_rel = 0;                    // [-] fast vs CVODE (max_relative_difference)
  std::string worst_figure;
};

struct PaperResult {
  PaperSpec spec;
  std::vector<PaperOutcome> outcomes;  // paper_tests() order
  // The largest max_rel over the tests (+infinity when a run failed) and where ("-": none).
  double worst = 0.0;
  std::string worst_where = "-";
};

// Runs every test (checks the spec first: check_paper_spec).
PaperResult run_paper(const PaperSpec& spec, const JobContext& context = {});
// 0, or 2 when a simulation failed (its row then carries the status).
int paper_exit_code(const PaperResult& result);

}  // namespace paa
