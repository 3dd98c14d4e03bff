// sensitivity.h: local and global sensitivity of the absorber's figures to its parameters, as a
// job (issue 10): read_sensitivity (study file to spec), run_sensitivity (spec to result: no
// file, no stderr), and in app/sensitivity_report.h what is written of it. `paa
// sensitivity STUDY.toml [--out DIR] [--threads N]` (app/sensitivity_command.cpp) runs it.
//
// Local: normalised sensitivities d ln y / d ln p = (p / y) dy/dp at the design point of the
// study file, for the parameters volume_C0, volume_D0, initial pressure, valve_area,
// discharge_coefficient, friction, heat_transfer_coefficient, force_ref, hysteresis.
// - Impact (stroke_used, peak_deceleration, absorbed_fraction): the relay's switching makes
//   these figures piecewise smooth in the parameters (a parameter change that adds or removes
//   a valve switch, or moves the peak from one force tooth to another, gives a kink or a jump),
//   and the kernel's event loop is not sensitivity-aware, so they are computed by central
//   finite differences of simulate() at rtol 1e-10 with relative step h (default 1e-3). Why
//   h = 1e-3: the figures carry integration noise of about 1e-9 relative at rtol 1e-10, so
//   the difference error is ~1e-9/h + O(h^2) ~ 1e-6 at h = 1e-3. Each entry is checked for
//   smoothness: the number of valve switches at p (1 - h), p, p (1 + h) and the agreement of
//   the forward and backward differences (within 10 %); an entry that fails is flagged
//   "non-smooth" (the derivative does not exist there; the central value is still printed).
// - Kinematic sine with the valve held open for the whole run (no relay: smooth): energy per
//   cycle by CVODES forward sensitivities (optim/forward_sensitivity.h), side by side with
//   central differences of simulate() on the same scenario (a replayed "open" command).
// - Kinematic sine with the relay ([controller]): energy per cycle by central differences
//   (non-smooth for the same reason as the impact; flagged the same way).
// Global: Morris elementary effects (mu*, sigma, per unit of normalised range) and Sobol
// first-order and total indices (Saltelli sampling, Saltelli 2010 / Jansen estimators,
// percentile bootstrap intervals) over the ranges of [[sensitivity.global.parameter]], for
// the impact figures, on the fast path at the global rtol. Seeded: the seed is printed and
// written.
//
// Study file: config tables (the design point; [test] must be an impact), then
//   [sensitivity]
//   rtol = 1e-10              # local runs
//   relative_step = 1e-3      # h
//   [sensitivity.kinematic]   # the kinematic tests
//   amplitude = 0.04          # [m] sine z = a (1 - cos 2 pi f t)
//   frequency = 1.0           # [Hz]
//   cycles = 2
//   [sensitivity.global]
//   seed = 1
//   rtol = 1e-8
//   morris_trajectories = 20
//   morris_levels = 4
//   sobol_samples = 256       # N: N (k + 2) runs
//   bootstrap = 200           # resamples of the Sobol intervals and of Morris mu*'s interval
//                             #   (over the trajectories; seed + 2, Sobol's seed + 1)
//   [[sensitivity.global.parameter]]
//   name = "device.valve_area"  # study_file.h names
//   min = 1e-6
//   max = 6e-6
// read_sensitivity throws InputError (file, key, rule) for a bad file, before any work;
// run_sensitivity throws InputError when the design point itself fails to simulate. Progress
// stages: "paa sensitivity (global, Morris)" and "paa sensitivity (global, Sobol)" (reported
// from the worker threads).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/scenario.h"
#include "optim/forward_sensitivity.h"
#include "optim/global_sensitivity.h"
#include "studies/job_context.h"
#include "studies/study_file.h"

namespace paa {

struct SensitivityRange {
  std::string name;  // registry key (core/parameters.h)
  double min = 0, max = 0;
};

struct SensitivitySpec {
  std::string path;                  // the study file as given (messages, the report)
  Config config;                     // the design point
  double rtol = 1e-10;               // local runs
  double relative_step = 1e-3;       // h
  SineDrive sine;                    // the kinematic tests
  bool global = false;               // [sensitivity.global] given
  MorrisOptions morris;              // its seed: the table's seed
  SaltelliOptions saltelli;          // its seed: the table's seed + 1
  MorrisBootstrap morris_bootstrap;  // mu*'s interval: `bootstrap` resamples, seed + 2
  double global_rtol = 1e-8;
  std::vector<SensitivityRange> ranges;
  std::vector<std::string> warnings;  // implausible values (the config's and the study's)
};
SensitivitySpec read_sensitivity(const std::string& path, const Overrides& overrides = {});
// The same on a study file already parsed (studies/study_file.h parse_study; the fuzzer's way in).
SensitivitySpec read_sensitivity_study(const StudyFile& file);

// One normalised central difference d ln y / d ln p.
struct LocalEntry {
  bool ok = false;                   // all three runs succeeded
  double value = 0;                  // d ln y / d ln p (central)
  double forward = 0, backward = 0;  // one-sided, normalised
  bool smooth = true;
  std::string note;
};

// The parameters of the local tables, in table order.
extern const SensitivityParameter kLocalParameters[9];
// The impact figures of the local and global tables, in table order.
extern const char* const kSensitivityFigures[3];

// The kinematic sine with the valve open: CVODES forward against central differences.
struct KinematicOpenRow {
  SensitivityParameter parameter{};
  double value = 0;   // p at the design point
  double cvodes = 0;  // d ln E / d ln p, CVODES forward
  LocalEntry fd;      // central differences (CVODE path)
};

struct SensitivityResult {
  SensitivitySpec spec;
  Scenario base;                                 // the design point
  int impact_switches = 0;                       // valve switches at the design point
  std::vector<std::vector<LocalEntry>> impact;   // [parameter][figure]
  KinematicSensitivity kinematic;                // CVODES, valve open
  double kinematic_energy = 0;                   // [J] mean energy per cycle (valve open)
  std::vector<KinematicOpenRow> kinematic_rows;  // only when kinematic.ok
  Scenario relay_scenario;                       // the sine with the relay
  int relay_switches = 0;
  std::vector<LocalEntry> relay;  // [parameter]
  // Global (spec.global): runs of each design, per figure the runs without it and the indices
  // (nullopt where a run lacks the figure).
  size_t morris_runs = 0, sobol_runs = 0;
  std::vector<long> morris_failures, sobol_failures;
  std::vector<std::optional<MorrisIndices>> morris;
  std::vector<std::optional<SobolIndices>> sobol;
};
SensitivityResult run_sensitivity(const SensitivitySpec& spec, const JobContext& context);

// The size before work (studies/work_estimate.h check_work; threads 0: every core).
void check_sensitivity_work(const SensitivitySpec& spec, int threads, bool force);

}  // namespace paa
