// simulate.h: one simulation of one scenario on either integration path. The event loop
// (simulate.cpp) wires small parts with one job each: the relay controller
// (relay_controller.h: ideal, sampled, delayed, or a replayed valve command), the drive's time
// events (time_events.h), the figure monitor (figure_monitor.h), the trajectory recorder
// (trajectory_recorder.h), and the end of an impact; figures.h says which figure is defined
// for which outcome.
//
// Contract: simulate() never throws for a numerical outcome and always ends: the work budget
// (IntegratorSettings: steps with rejected ones, rhs evaluations), max_valve_switches and a
// guard against a loop that stops advancing bound every run. A failed run returns status !=
// kOk with a reason and no figures (all std::nullopt; an optimiser treats the point as
// infeasible). It throws std::invalid_argument only for a programmer error (an invalid Device;
// user input is validated by config.h first).
//
// Events (all fire when their function rises through zero, located by the integrator, sign
// changes and grazing crossings alike: event_search.h):
//   0 relay: closed command -> |F_gas| - (F_ref + dF); open -> (F_ref - dF) - |F_gas|
//   1 impact bottoming: z - s
//   2 impact moving in: -zdot (the stop, z_max); moving out: -z (back at z = 0)
//   3 impact separation: -(F_gas + F_f): the rod can push the body but never pull it
// Time events (steps end exactly there): the drive's knots, controller ticks k T_s, valve
// transitions a dead time after a command, replayed command changes, cycle ends.
//
// Friction in the impact is exact Coulomb: at the stop the body stays at rest when the gas
// force cannot overcome the seal friction at rest (F_gas <= f_f, or the breakaway force F_s of
// the stribeck_friction effect); otherwise it moves back out with F_f = -f_f (-f(zdot) with
// the effect). Assumption (MODEL.md leaves it open): static friction is the friction law's
// value at zero speed (f_f without the effect: static and kinetic friction are equal).
// A body that stops at z <= 0 (it never entered: v0 ~ 0) has returned at once.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/device.h"
#include "core/drives.h"
#include "core/figures.h"
#include "core/integrator.h"
#include "core/model.h"
#include "core/relay_controller.h"
#include "core/scenario.h"
#include "core/trajectory_recorder.h"

namespace paa {

struct SimulationOptions {
  IntegratorKind integrator = IntegratorKind::kFast;
  IntegratorSettings settings;
  bool cvode_adams = false;  // CVODE path only: Adams instead of BDF
  long max_valve_switches = 2'000'000;
  // Trajectory sampling: explicit times (sorted), or every output_interval seconds when > 0,
  // or 2000 points over the run when both are empty/zero. The run's start is always sampled.
  std::vector<double> output_times;
  double output_interval = 0.0;  // [s]
  // Called every kProgressSteps calls of the integrator's step (one step or more each) with the
  // fraction of the run done, in [0, 1]: the larger of the time span reached, (t - t_start) /
  // (t_end - t_start) (t_end: the drive's end, or an impact's max_time, which an impact that
  // stops earlier never reaches), and the work budget used (settings.max_steps,
  // max_rhs_evaluations), since the run ends at the first of them: the progress of a long run
  // (issue 8). Empty: never. Called on the simulating thread; must not throw.
  std::function<void(double fraction)> on_progress;
};
constexpr long kProgressSteps = 4096;

struct SimulationResult {
  Status status = Status::kOk;
  std::string message;                    // the reason when status != kOk
  Outcome outcome = Outcome::kCompleted;  // what happened (the status a summary reports)
  bool impact = false;
  ImpactEnd impact_end = ImpactEnd::kNone;
  ImpactFigures impact_figures;
  KinematicFigures kinematic_figures;
  long valve_switches = 0;
  IntegratorStats stats;
  double t_start = 0, t_end = 0;  // [s]
  // Bookkeeping for the invariants (tests): state integrals at start and end.
  double mass_start = 0, mass_end = 0;               // [kg] m_C + m_D
  double energy_start = 0, energy_end = 0;           // [J] U_C + U_D
  double work_gas = 0, work_friction = 0, heat = 0;  // [J] over the run
  // [J] the heat the walls of the wall_heating effect store at the end (Model::wall_energy):
  // of the heat the gas gave them, the rest went to ambient through G (0 without the effect).
  double wall_energy = 0;
  bool ok() const { return status == Status::kOk; }
};

SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options = {},
                          Trajectory* trajectory = nullptr);

}  // namespace paa
