// simulate_command.h: `paa simulate [CONFIG] [--out DIR] ...`, one simulation of one
// configuration with its outputs.
//
//   paa simulate [CONFIG] [--out DIR] [--integrator fast|cvode] [--rtol X]
//                [--model energy|polytropic] [--polytropic-exponent N]
//                [--inlet-temperature-max] [--points N] [--max-steps N] [--no-plots]
//                [--speeds START:STOP:COUNT]  (an impact at many speeds: simulate_speeds.h)
//
// Without CONFIG the built-in default (core/config.h default_config(): the paper's device,
// impact M = 5 kg, v0 = 5 m/s, F_ref = 600 N, dF = 10 N, p_init = 0.5 MPa) is simulated.
// Writes, in DIR (default out/simulate):
//   timeseries.csv   t, z, zdot, F_e, F_gas, p_C, p_D, T_C, T_D, m_C, m_D, valve (SI units),
//                    --points N intervals over the run (default 2000)
//   summary.json     summary_json() (studies/summary.h) plus config_source, integrator,
//                    rtol, gas_model, polytropic_exponent (polytropic only),
//                    inlet_temperature_max, run_time_s (one run without trajectory output);
//                    SI units, stated in the file; peak temperatures of both chambers
//   simulation.png   z with the stroke, |F_gas| and F_e with F_ref +- dF, the valve, the
//                    pressures and both gas temperatures on one time axis (plots.h)
//   displacement.png, force.png, pressures.png, force_displacement.png (plots.h)
// and a short human summary on stdout.
// Errors: a bad CONFIG (or an inconsistent flag) throws InputError naming the file / flag and
// the rule, before anything is written (paa prints "paa: error: ..." and exits 1); a folder in
// use by another run is refused (OutputFolderError) before any work. Nothing in DIR changes
// until the whole run is staged (studies/output_folder.h): a run that fails half-way (a full
// disk: an error naming the file) leaves the folder as it was. A failed simulation (status
// integrator_failure, too_many_switches, non_physical, work_budget_exceeded) writes
// summary.json with its status and message only (the series and plots of an earlier run in
// DIR are removed: the folder describes one run) and returns exit code 2. An impact that
// bottomed out or hit its time limit writes everything and returns 3 (its undefined figures
// are null, core/figures.h). 0: a kinematic run completed, or an impact stopped the body
// (separated, returned, at_rest). Config warnings (implausible values) go to stderr and into
// summary.json "warnings".
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "core/config.h"
#include "core/device.h"
#include "core/integrator.h"
#include "core/scenario.h"
#include "core/simulate.h"

namespace paa {

struct SimulateArgs {
  std::string config_path;  // empty: default_config()
  std::string out_dir = "out/simulate";
  IntegratorKind integrator = IntegratorKind::kFast;
  double rtol = 1e-8;                 // [-] IntegratorSettings::rtol
  std::optional<GasModel> gas_model;  // absent: energy model (baseline)
  // [-] n of the polytropic model; absent: kappa' = 1 + R/c_v of the configured gas.
  std::optional<double> polytropic_exponent;
  bool inlet_temperature_max = false;  // paper eq 19: T_0 = max(T_C, T_D)
  long points = 2000;  // trajectory intervals over the run; 0 = simulate()'s default sampling
  long max_steps = 0;  // steps allowed, rejected ones included; 0 = IntegratorSettings' default
  bool plots = true;   // make the PNG plots
  bool force = false;  // allow --points above kPointsWithoutForce
  // Hook of in-process callers (the Python module): a config already read (parse_config of a
  // TOML text), simulated instead of config_path's.
  std::optional<Config> config;
  std::string speeds;  // "START:STOP:COUNT": the impact at many speeds (simulate_speeds.h)
  std::vector<std::string> sets;  // --set table.key=value (core/overrides.h)
};

// Size checks: --points above kPointsWithoutForce needs --force (the message gives the size of
// timeseries.csv); above kMaxPoints it is refused.
constexpr long kPointsWithoutForce = 1'000'000;
constexpr long kMaxPoints = 100'000'000;

// The scenario and options run_simulate() simulates (exposed for tests and other studies).
// Throws InputError for a bad file or inconsistent flags.
struct SimulateSetup {
  Config config;
  Scenario scenario;
  SimulationOptions options;  // no trajectory sampling set (run_simulate() adds it)
};
SimulateSetup simulate_setup(const SimulateArgs& args);

// Runs the command; returns the process exit code (0, 2 or 3, see above). Human summary
// on `out`. Throws InputError (nothing written) or std::runtime_error (an output failed).
int run_simulate(const SimulateArgs& args, std::ostream& out);

}  // namespace paa
