// simulate_job.h: the job of `paa simulate` (app/simulate_command.h is its command and writer):
// the arguments read into a scenario (simulate_setup), one run with its trajectory
// (run_simulate_job); summary.json's content is the writer's (app/simulate_command.h
// simulate_summary_json). Nothing here writes a file or prints; the Python module
// (app/python/jobs.cpp) calls these directly.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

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

// The scenario and options a run simulates (the job's spec). Throws InputError for a bad file
// or inconsistent flags.
struct SimulateSetup {
  Config config;
  Scenario scenario;
  SimulationOptions options;  // no trajectory sampling set (run_simulate_job() adds it)
};
SimulateSetup simulate_setup(const SimulateArgs& args);

// One run: a first simulation without a trajectory (its wall time is the simulation's cost, and
// it gives the run's length: an impact ends on an event), then, when it succeeded and
// `points` > 0, the same simulation with `points` intervals of trajectory output over that
// length (the trajectory only interpolates the same steps: the same figures). A failed first
// run is the result, with no trajectory.
//
// `progress` (optional) is told the fraction of the whole job done, in [0, 1], every few
// thousand steps: the first simulation counts for the first half, the second for the rest
// (assumed: the two cost the same; a failed first run ends the job at one half).
struct SimulateRun {
  SimulationResult result;
  Trajectory trajectory;  // empty for a failed run
  double run_time = 0.0;  // [s] wall time of the first simulation
};
SimulateRun run_simulate_job(const SimulateSetup& setup, long points,
                             const std::function<void(double fraction)>& progress = {});

// summary.json's content: app/simulate_command.h simulate_summary_json.

// The command's exit code for a run (ExitCode, studies/exit_code.h): 2 a failed simulation, 3 an
// impact that did not stop the body (bottomed out, time limit), 0 otherwise.
int simulate_exit_code(const SimulationResult& result);

}  // namespace paa
