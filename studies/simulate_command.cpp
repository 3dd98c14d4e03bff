#include "studies/simulate_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands.h"
#include "core/config.h"
#include "core/effects.h"
#include "core/relay_controller.h"
#include "core/timer.h"
#include "studies/cli_checks.h"
#include "studies/io.h"
#include "studies/output_folder.h"
#include "studies/plots.h"
#include "studies/simulate_speeds.h"
#include "studies/summary.h"

namespace paa {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// The key figures with units, for a human.
std::string human_summary(const SimulateSetup& setup, const SimulationResult& r, double run_time) {
  std::ostringstream o;
  o << "paa simulate: " << setup.config.source << " (" << drive_name(setup.scenario.drive.kind)
    << " drive, " << kGasModelNames.name(setup.scenario.options.gas_model) << " model, "
    << integrator_name(setup.options.integrator) << " integrator, rtol "
    << format_number(setup.options.settings.rtol) << ")\n";
  o << "  status                   " << outcome_name(r.outcome);
  if (!r.ok()) o << ": " << r.message;
  o << "\n";
  // An undefined figure (core/figures.h) reads "undefined", never a number.
  auto figure = [](const std::optional<double>& v, double scale, int digits, const char* unit) {
    return v ? fixed(*v * scale, digits) + unit : std::string("undefined");
  };
  if (r.impact) {
    const ImpactFigures& f = r.impact_figures;
    o << "  stroke used              " << figure(f.stroke_used, 1e3, 3, " mm") << "\n";
    o << "  peak force               " << figure(f.peak_force, 1.0, 1, " N") << "\n";
    o << "  peak deceleration        " << figure(f.peak_deceleration, 1.0, 1, " m/s^2") << "\n";
    o << "  rebound speed            " << figure(f.rebound_speed, 1.0, 4, " m/s") << "\n";
    o << "  dissipated energy        " << figure(f.dissipated_energy, 1.0, 4, " J") << "\n";
    o << "  absorbed fraction        " << figure(f.absorbed_fraction, 1.0, 4, "") << "\n";
    o << "  force-stroke efficiency  " << figure(f.force_stroke_efficiency, 1.0, 4, "") << "\n";
    o << "  bottomed out             " << (f.bottomed_out ? "yes" : "no") << "\n";
    if (f.speed_at_end_stop)
      o << "  speed at the end stop    " << figure(f.speed_at_end_stop, 1.0, 4, " m/s") << "\n";
    o << "  peak pressure            " << figure(f.peak_pressure, 1e-6, 4, " MPa (abs)") << "\n";
  } else {
    const KinematicFigures& k = r.kinematic_figures;
    o << "  peak force               " << figure(k.peak_force, 1.0, 1, " N") << "\n";
    o << "  min force                " << figure(k.min_force, 1.0, 1, " N") << "\n";
    o << "  peak pressure C          " << figure(k.peak_pressure_C, 1e-6, 4, " MPa (abs)") << "\n";
    o << "  peak pressure D          " << figure(k.peak_pressure_D, 1e-6, 4, " MPa (abs)") << "\n";
    o << "  energy per cycle         ";
    if (k.energy_per_cycle.empty()) o << "undefined";
    for (size_t i = 0; i < k.energy_per_cycle.size(); ++i)
      o << (i ? ", " : "") << fixed(k.energy_per_cycle[i], 4);
    o << (k.energy_per_cycle.empty() ? "\n" : " J\n");
  }
  o << "  valve switches           " << r.valve_switches << "\n";
  o << "  steps / rejected / rhs   " << r.stats.steps << " / " << r.stats.rejected_steps << " / "
    << r.stats.rhs_evaluations << "\n";
  o << "  run time (1 simulation)  " << fixed(run_time * 1e3, 3) << " ms\n";
  return o.str();
}

}  // namespace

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

int run_simulate(const SimulateArgs& args, std::ostream& out) {
  // issue 12: --speeds START:STOP:COUNT runs the design at many speeds (simulate_speeds.h).
  if (!args.speeds.empty()) return run_simulate_speeds(args, parse_speed_range(args.speeds), out);
  const SimulateSetup setup = simulate_setup(args);  // throws before anything is written
  for (const std::string& w : setup.config.warnings)
    std::cerr << "paa simulate: warning: " << w << "\n";
  // The output folder is locked (or refused) before any work; nothing in it changes until the
  // whole run is staged (studies/output_folder.h).
  OutputFolder folder(args.out_dir, "simulate");

  // A first run without a trajectory: its wall time is the simulation's cost, and it gives
  // the run's length (an impact ends on an event), over which the trajectory run then takes
  // `points` intervals. The trajectory only interpolates the same steps: same figures.
  SimulationOptions options = setup.options;
  const Stopwatch clock;
  const SimulationResult probe = simulate(setup.scenario, options);
  const double run_time = clock.seconds();
  Trajectory trajectory;
  SimulationResult result = probe;
  if (probe.ok()) {
    if (args.points > 0 && probe.t_end > probe.t_start)
      options.output_interval = (probe.t_end - probe.t_start) / static_cast<double>(args.points);
    result = simulate(setup.scenario, options, &trajectory);
  }

  nlohmann::json summary = summary_json(result);
  summary["format"] = "paa-simulate/1";
  summary["provenance"] = provenance_json(setup.config);
  summary["config_source"] = setup.config.source;
  summary["integrator"] = integrator_name(setup.options.integrator);
  summary["rtol"] = setup.options.settings.rtol;
  summary["gas_model"] = kGasModelNames.name(setup.scenario.options.gas_model);
  // The effects switched on ([effects.<id>] tables, core/effects.h), by id and parameter; the
  // key is absent for the baseline model (no effect on), as before issue 10.
  if (setup.scenario.effects.any()) summary["effects"] = effects_json(setup.scenario.effects);
  if (setup.scenario.options.gas_model == GasModel::kPolytropic)
    summary["polytropic_exponent"] = setup.scenario.options.polytropic_exponent;
  summary["inlet_temperature_max"] = setup.scenario.options.inlet_temperature_max;
  summary["run_time_s"] = run_time;  // wall time of one simulation without trajectory output
  summary["warnings"] = setup.config.warnings;

  const std::string dir = args.out_dir;
  if (!result.ok()) {
    folder.write("summary.json", json_text(summary));
    folder.commit();  // the folder now holds this (failed) run only: old series and plots go
    out << human_summary(setup, result, run_time);
    out << "  wrote " << dir << "/summary.json (failed simulation: no time series, no plots)\n";
    return exit_code(ExitCode::kRunFailed);
  }
  folder.write("timeseries.csv", timeseries_csv(trajectory));
  folder.write("summary.json", json_text(summary));
  std::vector<std::string> written;
  std::string plot_error;
  if (args.plots) {
    const std::string title =
        setup.config.source + " (" + drive_name(setup.scenario.drive.kind) + ")";
    plot_timeseries(folder.staging(), "timeseries.csv", "", title, &plot_error, &written);
    const Controller& ctrl = setup.config.controller;
    SimulationMarks marks;
    marks.stroke = setup.config.device.geometry.stroke;
    marks.force_ref = setup.scenario.drive.kind == DriveKind::kImpact
                          ? scheduled_force_ref(ctrl, setup.scenario.drive.impact.speed)
                          : ctrl.force_ref;
    marks.hysteresis = ctrl.hysteresis;
    marks.valve = setup.config.device.valve_area > 0.0;
    std::string e;
    if (plot_simulation(folder.staging(), "simulation", "timeseries.csv", title, marks, &e))
      written.push_back("simulation.png");
    else
      plot_error += e + "\n";
  }
  folder.commit();
  out << human_summary(setup, result, run_time);
  out << "  wrote " << dir << "/timeseries.csv (" << trajectory.samples.size() << " rows), " << dir
      << "/summary.json";
  for (const std::string& w : written) out << ", " << dir << "/" << w;
  out << "\n";
  if (!plot_error.empty()) std::cerr << "paa simulate: warning: plots: " << plot_error << "\n";
  // The run ended, but not in a stop of the body (some figures are null): the answer is no.
  return exit_code(result.impact && !stopped_the_body(result.outcome) ? ExitCode::kNegative
                                                                      : ExitCode::kDone);
}

void register_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto integrator = std::make_shared<std::string>("fast");
  auto model = std::make_shared<std::string>("energy");
  auto exponent = std::make_shared<double>(0.0);
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Simulate one configuration (TOML; the built-in default without CONFIG)");
  cmd->add_option("config", args->config_path, "configuration file (TOML, RECORDINGS.md keys)");
  add_set_option(cmd, &args->sets, "config (or the built-in default)");
  cmd->add_option("--out", args->out_dir, "output folder")->capture_default_str();
  cmd->add_option("--integrator", *integrator, "integration path")
      ->check(CLI::IsMember(kIntegratorNames.names()))
      ->capture_default_str();
  cmd->add_option("--rtol", args->rtol, "relative tolerance")
      ->check(rtol_check())
      ->capture_default_str();
  cmd->add_option("--model", *model, "gas model")
      ->check(CLI::IsMember(kGasModelNames.names()))
      ->capture_default_str();
  CLI::Option* exp_opt = cmd->add_option("--polytropic-exponent", *exponent,
                                         "n of the polytropic model (default kappa' = 1 + R/cv)");
  cmd->add_flag("--inlet-temperature-max", args->inlet_temperature_max,
                "valve law with T_0 = max(T_C, T_D) (paper eq 19)");
  cmd->add_option("--points", args->points,
                  "trajectory intervals over the run (0 = simulate()'s default sampling)")
      ->check(count_check(0, kMaxPoints))
      ->capture_default_str();
  cmd->footer(
      "Exit codes: 0 the run ended as it should (a kinematic drive completed; an impact "
      "stopped the body: separated, returned or at_rest); 3 an impact that bottomed_out or hit "
      "the time_limit (summary.json, time series and plots are written; the figures that are "
      "undefined then are null); 2 the simulation failed (integrator_failure, "
      "too_many_switches, non_physical, work_budget_exceeded: summary.json only); 1 bad input "
      "or an output error (nothing written).");
  cmd->add_option("--max-steps", args->max_steps,
                  "work budget: steps allowed, rejected ones included (default: the kernel's)")
      ->check(count_check(1, 1000000000));
  cmd->add_flag("--force", args->force, "run a job larger than the size checks allow");
  cmd->add_option("--speeds", args->speeds,
                  "START:STOP:COUNT: run an impact config at COUNT speeds (table, speeds.csv)");
  cmd->add_flag("--no-plots{false}", args->plots, "skip the PNG plots");
  cmd->callback([args, integrator, model, exponent, exp_opt]() {
    SimulateArgs a = *args;
    a.integrator = *integrator == "cvode" ? IntegratorKind::kCvode : IntegratorKind::kFast;
    if (*model == "polytropic") a.gas_model = GasModel::kPolytropic;
    if (*model == "energy") a.gas_model = GasModel::kEnergy;
    if (exp_opt->count() > 0) a.polytropic_exponent = *exponent;
    command_exit_code() = run_simulate(a, std::cout);
  });
}

}  // namespace paa
