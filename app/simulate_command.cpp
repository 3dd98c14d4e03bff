#include "app/simulate_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/io.h"
#include "app/output_folder.h"
#include "app/plots.h"
#include "app/report_json.h"
#include "app/simulate_speeds_report.h"
#include "core/config.h"
#include "core/effects.h"
#include "core/relay_controller.h"
#include "core/text.h"
#include "core/timer.h"
#include "studies/simulate_speeds.h"
#include "studies/summary.h"

namespace paa {

nlohmann::json simulate_summary_json(const SimulateSetup& setup, const SimulateRun& run) {
  nlohmann::json summary = summary_json(run.result);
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
  summary["run_time_s"] = run.run_time;  // wall time of one simulation without trajectory output
  summary["warnings"] = setup.config.warnings;
  return summary;
}

std::string simulate_human_summary(const SimulateSetup& setup, const SimulateRun& run) {
  const SimulationResult& r = run.result;
  const double run_time = run.run_time;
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
    return v ? fixed_decimals(*v * scale, digits) + unit : std::string("undefined");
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
      o << (i ? ", " : "") << fixed_decimals(k.energy_per_cycle[i], 4);
    o << (k.energy_per_cycle.empty() ? "\n" : " J\n");
  }
  o << "  valve switches           " << r.valve_switches << "\n";
  o << "  steps / rejected / rhs   " << r.stats.steps << " / " << r.stats.rejected_steps << " / "
    << r.stats.rhs_evaluations << "\n";
  o << "  run time (1 simulation)  " << fixed_decimals(run_time * 1e3, 3) << " ms\n";
  return o.str();
}

namespace {

// issue 12: --speeds START:STOP:COUNT, the design at many speeds (studies/simulate_speeds.h):
// the setup checked before anything is written, the folder locked, the runs, speeds.csv and
// summary.json (app/simulate_speeds_report.h) written all at once, the table on `out`.
int simulate_speeds_command(const SimulateArgs& args, const std::vector<double>& speeds,
                            std::ostream& out) {
  const SimulateSetup setup = simulate_setup(args);  // throws before anything is written
  check_speeds_setup(setup);
  for (const std::string& w : setup.config.warnings)
    std::cerr << "paa simulate: warning: " << w << "\n";
  OutputFolder folder(args.out_dir, "simulate");
  // Quiet (a context by default): each impact takes milliseconds; the table follows at once.
  const SimulateSpeedsResult result = run_simulate_speeds(setup, speeds);
  write_simulate_speeds(setup, result, folder.staging());
  folder.commit();
  out << "paa simulate " << setup.config.source << " at " << speeds.size() << " speeds ("
      << integrator_name(setup.options.integrator) << ", rtol " << setup.options.settings.rtol
      << ")\n\n"
      << speeds_markdown(result) << "\n  wrote " << args.out_dir << "/speeds.csv, " << args.out_dir
      << "/summary.json\n";
  return simulate_speeds_exit_code(result);
}

}  // namespace

int run_simulate(const SimulateArgs& args, std::ostream& out) {
  if (!args.speeds.empty())
    return simulate_speeds_command(args, parse_speed_range(args.speeds), out);
  const SimulateSetup setup = simulate_setup(args);  // throws before anything is written
  for (const std::string& w : setup.config.warnings)
    std::cerr << "paa simulate: warning: " << w << "\n";
  // The output folder is locked (or refused) before any work; nothing in it changes until the
  // whole run is staged (app/output_folder.h).
  OutputFolder folder(args.out_dir, "simulate");

  // The progress of a long run (issue 8: every command that can take over 10 s): silent for
  // the first kSilentSeconds (most runs take milliseconds), then a line per 10 % of the job
  // (app/io.h Progress: elapsed and time left, the latter assumed in proportion to the simulated
  // time; the work budget may end the run sooner).
  constexpr double kSilentSeconds = 2.0;
  const double start = now_seconds();
  std::unique_ptr<Progress> bar;
  long shown = 0;
  const SimulateRun run = run_simulate_job(setup, args.points, [&](double fraction) {
    if (!bar) {
      if (now_seconds() - start < kSilentSeconds) return;
      bar = std::make_unique<Progress>("paa simulate (per mille of the run)", 1000, start);
    }
    const long done = static_cast<long>(1000.0 * fraction);
    if (done > shown) bar->advance(done - shown), shown = done;
  });
  if (bar) bar->finish();
  const SimulationResult& result = run.result;
  const nlohmann::json summary = simulate_summary_json(setup, run);

  const std::string dir = args.out_dir;
  if (!result.ok()) {
    folder.write("summary.json", json_text(summary));
    folder.commit();  // the folder now holds this (failed) run only: old series and plots go
    out << simulate_human_summary(setup, run);
    out << "  wrote " << dir << "/summary.json (failed simulation: no time series, no plots)\n";
    return simulate_exit_code(result);
  }
  folder.write("timeseries.csv", timeseries_csv(run.trajectory));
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
  out << simulate_human_summary(setup, run);
  out << "  wrote " << dir << "/timeseries.csv (" << run.trajectory.samples.size() << " rows), "
      << dir << "/summary.json";
  for (const std::string& w : written) out << ", " << dir << "/" << w;
  out << "\n";
  if (!plot_error.empty()) std::cerr << "paa simulate: warning: plots: " << plot_error << "\n";
  return simulate_exit_code(result);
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
