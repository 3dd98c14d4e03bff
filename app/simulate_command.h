// simulate_command.h: `paa simulate [CONFIG] [--out DIR] ...`, one simulation of one
// configuration with its outputs: the job is studies/simulate_job.h (setup, run, summary JSON);
// this is its command and writer (output folder, CSV, plots, the human summary).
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
//   summary.json     summary_json() (app/report_json.h) plus config_source, integrator,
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
// until the whole run is staged (app/output_folder.h): a run that fails half-way (a full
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
#include <nlohmann/json.hpp>

#include "studies/simulate_job.h"

namespace paa {

// Runs the command; returns the process exit code (0, 2 or 3, see above). Human summary
// on `out`. Throws InputError (nothing written) or std::runtime_error (an output failed).
int run_simulate(const SimulateArgs& args, std::ostream& out);

// summary.json (paa-simulate/1): summary_json() (app/report_json.h) with the format tag, the
// provenance, the config source, integrator, rtol, gas model, effects, polytropic exponent,
// inlet_temperature_max, run_time_s and the config's warnings.
nlohmann::json simulate_summary_json(const SimulateSetup& setup, const SimulateRun& run);

// The key figures of a run with units, for a human (what run_simulate prints before the
// "wrote" line).
std::string simulate_human_summary(const SimulateSetup& setup, const SimulateRun& run);

}  // namespace paa
