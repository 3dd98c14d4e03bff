#include "studies/simulate_job.h"

#include <fmt/format.h>

#include <string>

#include "core/config.h"
#include "core/effects.h"
#include "core/input_error.h"
#include "core/overrides.h"
#include "core/timer.h"
#include "studies/exit_code.h"

namespace paa {

SimulateSetup simulate_setup(const SimulateArgs& args) {
  SimulateSetup s;
  // Rules of the flags, checked before anything is read or written (the command line checks
  // them too, cli_checks.h; these hold for in-process callers).
  if (!(args.rtol >= 1e-14 && args.rtol <= 1e-2))
    throw InputError("--rtol " + fmt::format("{}", args.rtol) +
                     ": must be a finite number in [1e-14, 1e-2] (a relative tolerance)");
  if (args.points < 0 || args.points > kMaxPoints)
    throw InputError("--points " + std::to_string(args.points) + ": must be in [0, " +
                     std::to_string(kMaxPoints) + "]");
  if (args.points > kPointsWithoutForce && !args.force) {
    throw InputError(fmt::format(
        "--points {}: timeseries.csv would have {} rows (about {:.0f} MB, one row ~ 200 bytes); "
        "at most {} without --force",
        args.points, args.points + 1, 200e-6 * static_cast<double>(args.points),
        kPointsWithoutForce));
  }
  if (args.max_steps < 0)
    throw InputError("--max-steps " + std::to_string(args.max_steps) + ": must be >= 1");
  const bool polytropic = args.gas_model && *args.gas_model == GasModel::kPolytropic;
  if (args.polytropic_exponent && !polytropic)
    throw InputError("--polytropic-exponent: needs --model polytropic");
  if (args.polytropic_exponent &&
      !(*args.polytropic_exponent > 0.0 && *args.polytropic_exponent <= 10.0))
    throw InputError("--polytropic-exponent " + fmt::format("{}", *args.polytropic_exponent) +
                     ": must be a finite number in (0, 10]");

  s.config = args.config ? *args.config
                         : load_config_or_default(args.config_path, parse_overrides(args.sets));
  s.scenario = make_scenario(s.config);
  if (polytropic) {
    s.scenario.options.gas_model = GasModel::kPolytropic;
    // Assumption: without an explicit exponent the polytropic model uses kappa' = 1 + R/c_v,
    // the adiabatic exponent of the energy model (MODEL.md 2), not the valve law's kappa.
    s.scenario.options.polytropic_exponent =
        args.polytropic_exponent ? *args.polytropic_exponent : s.scenario.device.gas.kappa_energy();
  }
  s.scenario.options.inlet_temperature_max = args.inlet_temperature_max;
  s.options.integrator = args.integrator;
  s.options.settings.rtol = args.rtol;
  if (args.max_steps > 0) s.options.settings.max_steps = args.max_steps;
  return s;
}

SimulateRun run_simulate_job(const SimulateSetup& setup, long points,
                             const std::function<void(double fraction)>& progress) {
  SimulationOptions options = setup.options;
  // Half the job per simulation, each in proportion to the simulated time it has reached.
  double offset = 0.0;
  if (progress) {
    options.on_progress = [&progress, &offset](double f) { progress(offset + 0.5 * f); };
  }
  SimulateRun run;
  const Stopwatch clock;
  const SimulationResult probe = simulate(setup.scenario, options);
  run.run_time = clock.seconds();
  if (!probe.ok()) {
    run.result = probe;
    return run;
  }
  if (points > 0 && probe.t_end > probe.t_start)
    options.output_interval = (probe.t_end - probe.t_start) / static_cast<double>(points);
  offset = 0.5;
  run.result = simulate(setup.scenario, options, &run.trajectory);
  return run;
}

int simulate_exit_code(const SimulationResult& result) {
  if (!result.ok()) return exit_code(ExitCode::kRunFailed);
  // The run ended, but not in a stop of the body (some figures are null): the answer is no.
  return exit_code(result.impact && !stopped_the_body(result.outcome) ? ExitCode::kNegative
                                                                      : ExitCode::kDone);
}

}  // namespace paa
