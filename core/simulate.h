// simulate.h: the event loop. One simulation of one scenario on either integration path:
// the relay controller (ideal, sampled, delayed) or a replayed valve command, the drive's
// knots, the end of an impact, the figures of MODEL.md section 6, and an optional trajectory.
//
// Contract: simulate() never throws for a numerical outcome. A failed integration returns
// status != kOk with a reason; figures are then those reached so far and must not be used
// (an optimiser treats the point as infeasible). It throws std::invalid_argument only for a
// programmer error (an invalid Device; user input is validated by config.h first).
//
// Events (all fire when their function rises through zero, located by the integrator):
//   0 relay: closed command -> |F_gas| - (F_ref + dF); open -> (F_ref - dF) - |F_gas|
//   1 impact bottoming: z - s
//   2 impact moving in: -zdot (the stop, z_max); moving out: -z (back at z = 0)
//   3 impact separation: -(F_gas + F_f): the rod can push the body but never pull it
// Time events (steps end exactly there): the drive's knots, controller ticks k T_s, valve
// transitions a dead time after a command, replayed command changes, cycle ends.
//
// Friction in the impact is exact Coulomb: at the stop the body stays at rest when the gas
// force cannot overcome the seal friction (F_gas <= f_f); otherwise it moves back out with
// F_f = -f_f. Assumption (MODEL.md leaves it open): static and kinetic friction are equal.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/device.h"
#include "core/drives.h"
#include "core/integrator.h"
#include "core/model.h"

namespace paa {

// A recorded valve command (zero-order hold): command[i] holds from t[i] to t[i+1].
struct ValveSchedule {
  std::vector<double> t;     // [s] strictly increasing
  std::vector<int> command;  // 0 closed, 1 open
};

struct Scenario {
  Device device;
  Effects effects;
  ModelOptions options;
  Controller controller;
  InitialState initial;
  DriveSpec drive;
  std::optional<ValveSchedule> valve_replay;  // replaces the relay when present
};

struct SimulationOptions {
  IntegratorKind integrator = IntegratorKind::kFast;
  IntegratorSettings settings;
  bool cvode_adams = false;  // CVODE path only: Adams instead of BDF
  long max_valve_switches = 2'000'000;
  // Trajectory sampling: explicit times (sorted), or every output_interval seconds when > 0,
  // or 2000 points over the run when both are empty/zero. The run's start is always sampled.
  std::vector<double> output_times;
  double output_interval = 0.0;  // [s]
};

enum class Status {
  kOk,
  kIntegratorFailure,  // step size too small, CVODE error, too many steps
  kTooManySwitches,    // the relay chattered past max_valve_switches
  kNonPhysical,        // the initial state or the drive leaves the model's domain
};
const char* status_name(Status status);

enum class ImpactEnd {
  kNone,         // a kinematic drive, or not ended
  kSeparated,    // contact force fell to zero while the body moved back out
  kReturned,     // the rod returned to z = 0 with the body
  kAtRest,       // the body stopped and friction holds it (rebound speed 0)
  kBottomedOut,  // z reached the stroke s: the absorber failed to stop the body
  kTimeLimit,    // still in contact at ImpactDrive::max_time
};
const char* impact_end_name(ImpactEnd end);

struct ImpactFigures {
  double stroke_used = 0;              // [m] z_max
  double peak_deceleration = 0;        // [m/s^2] max(F_gas + F_f) / (M + m)
  double peak_force = 0;               // [N] max F_e
  double rebound_speed = 0;            // [m/s] |zdot| at separation (0 at rest; see bottomed_out)
  double dissipated_energy = 0;        // [J] 1/2 M (v0^2 - v_r^2); bottomed: energy taken before
  double absorbed_fraction = 0;        // [-] dissipated_energy / (1/2 M v0^2)
  double force_stroke_efficiency = 0;  // [-] 1/2 M v0^2 / (peak_force z_max)
  bool bottomed_out = false;
  double peak_pressure = 0;      // [Pa] max over both chambers
  double work_to_stop = 0;       // [J] absorber work int F_e dz from contact to the stop
  double speed_at_end_stop = 0;  // [m/s] when bottomed out: the speed that hits the end stop
  double duration = 0;           // [s] contact time
};

struct KinematicFigures {
  double peak_force = 0;                 // [N] max F_e
  double min_force = 0;                  // [N] min F_e
  double peak_pressure_C = 0;            // [Pa]
  double peak_pressure_D = 0;            // [Pa]
  std::vector<double> energy_per_cycle;  // [J] loop integral of F_e dz of each cycle
};

// One sample of the trajectory. SI units.
struct Sample {
  double t, z, zdot, F_e, F_gas, p_C, p_D, T_C, T_D, m_C, m_D;
  int valve;    // the valve itself (after any dead time): 1 open
  int command;  // the controller's command
  double work_gas, work_friction, heat, internal_energy;  // [J]
};

struct Trajectory {
  std::vector<Sample> samples;
  std::vector<double> switch_times;  // [s] every actual valve transition
};

struct SimulationResult {
  Status status = Status::kOk;
  std::string message;  // the reason when status != kOk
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
  bool ok() const { return status == Status::kOk; }
};

SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options = {},
                          Trajectory* trajectory = nullptr);

}  // namespace paa
