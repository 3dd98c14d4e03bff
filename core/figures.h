// figures.h: what happened in one simulation (its outcome) and its figures (MODEL.md 6), with
// the one rule of which figure is defined for which outcome. Every writer (summary.json, CSV,
// Markdown) reads the figures from here: an undefined figure is std::nullopt (null in JSON,
// an empty cell in CSV and tables), never a number.
//
// Impact figures by outcome (x: defined; -: undefined):
//
//   figure                    stopped(*)  bottomed_out  time_limit        failed
//   stroke_used               x           x (= s)       x if it stopped   -
//   work_to_stop              x           x (to z = s)  x if it stopped   -
//   speed_at_end_stop         -           x             -                 -
//   peak_force, peak_gas_force,
//   peak_deceleration,
//   peak_pressure, contact_time,
//   rebound_speed,
//   dissipated_energy,
//   absorbed_fraction,
//   force_stroke_efficiency   x           -             -                 -
//
//   (*) stopped: the body stopped inside the stroke and the impact ended by separation, by the
//   rod's return to z = 0 or at rest (rebound speed 0).
//
// Bottomed out: the body reached the end stop (z = s) still moving. The model ends there: the
// end-stop hit itself (its force, the deceleration it gives, the rebound after it) is not
// modelled, so every figure that would include it is undefined; in particular the peak
// deceleration does not silently leave the hit out. What is known is the stroke (all of it),
// the speed that hits the stop and the absorber's work up to it.
// Time limit: the body is still in contact at ImpactDrive::max_time; the contact's peaks,
// rebound and energy are not known yet. Only the stroke (and the work to the stop) is final,
// once the body has stopped and moves back out.
// Kinematic drives: every figure is defined when the run completed, none when it failed.
#pragma once

#include <optional>
#include <vector>

#include "core/names.h"

namespace paa {

// The numerical outcome of the integration.
enum class Status {
  kOk,                  // the run reached its end (an impact end, or the drive's end)
  kIntegratorFailure,   // step size too small or not finite, CVODE error, a refused rtol
  kTooManySwitches,     // the relay chattered past max_valve_switches
  kNonPhysical,         // the initial state or the drive leaves the model's domain
  kWorkBudgetExceeded,  // the work budget (steps, rhs evaluations) was used up
};
constexpr NameTable<Status, 5> kStatusNames{{{
    {Status::kOk, "ok"},
    {Status::kIntegratorFailure, "integrator failure"},
    {Status::kTooManySwitches, "too many valve switches"},
    {Status::kNonPhysical, "non-physical state"},
    {Status::kWorkBudgetExceeded, "work budget exceeded"},
}}};
inline const char* status_name(Status status) { return kStatusNames.name(status); }

enum class ImpactEnd {
  kNone,         // a kinematic drive, or not ended
  kSeparated,    // contact force fell to zero while the body moved back out
  kReturned,     // the rod returned to z = 0 with the body
  kAtRest,       // the body stopped and friction holds it (rebound speed 0)
  kBottomedOut,  // z reached the stroke s: the absorber failed to stop the body
  kTimeLimit,    // still in contact at ImpactDrive::max_time
};
constexpr NameTable<ImpactEnd, 6> kImpactEndNames{{{
    {ImpactEnd::kNone, "none"},
    {ImpactEnd::kSeparated, "separated"},
    {ImpactEnd::kReturned, "returned to z = 0"},
    {ImpactEnd::kAtRest, "at rest"},
    {ImpactEnd::kBottomedOut, "bottomed out"},
    {ImpactEnd::kTimeLimit, "time limit"},
}}};
inline const char* impact_end_name(ImpactEnd end) { return kImpactEndNames.name(end); }

// What happened, in one word: the status a summary reports.
enum class Outcome {
  kCompleted,           // a kinematic drive ran to its end
  kSeparated,           // impact: stopped, then rebounded and left the rod
  kReturned,            // impact: stopped, rebounded and the rod returned to z = 0 with it
  kAtRest,              // impact: stopped and held by friction
  kBottomedOut,         // impact: reached the end stop still moving
  kTimeLimit,           // impact: cut by max_time while in contact
  kIntegratorFailure,   // failed: see Status
  kTooManySwitches,     // failed
  kNonPhysical,         // failed
  kWorkBudgetExceeded,  // failed
};
// The names every table and summary.json use.
constexpr NameTable<Outcome, 10> kOutcomeNames{{{
    {Outcome::kCompleted, "completed"},
    {Outcome::kSeparated, "separated"},
    {Outcome::kReturned, "returned"},
    {Outcome::kAtRest, "at_rest"},
    {Outcome::kBottomedOut, "bottomed_out"},
    {Outcome::kTimeLimit, "time_limit"},
    {Outcome::kIntegratorFailure, "integrator_failure"},
    {Outcome::kTooManySwitches, "too_many_switches"},
    {Outcome::kNonPhysical, "non_physical"},
    {Outcome::kWorkBudgetExceeded, "work_budget_exceeded"},
}}};
inline const char* outcome_name(Outcome outcome) { return kOutcomeNames.name(outcome); }
Outcome outcome_of(Status status, bool impact, ImpactEnd end);
bool is_failure(Outcome outcome);
// An impact that stopped the body inside the stroke (separated, returned, at rest).
bool stopped_the_body(Outcome outcome);

struct ImpactFigures {
  std::optional<double> stroke_used;              // [m] z_max
  std::optional<double> peak_deceleration;        // [m/s^2] max(F_gas + F_f) / (M + m)
  std::optional<double> peak_force;               // [N] max F_e
  std::optional<double> peak_gas_force;           // [N] max |F_gas|, the relay's input
  std::optional<double> rebound_speed;            // [m/s] |zdot| at separation (0 at rest)
  std::optional<double> dissipated_energy;        // [J] 1/2 M (v0^2 - v_r^2)
  std::optional<double> absorbed_fraction;        // [-] dissipated_energy / (1/2 M v0^2)
  std::optional<double> force_stroke_efficiency;  // [-] 1/2 M v0^2 / (peak_force z_max)
  std::optional<double> peak_pressure;            // [Pa] max over both chambers
  std::optional<double> peak_temperature_C;       // [K] max T_C (the seals' limit)
  std::optional<double> peak_temperature_D;       // [K] max T_D
  std::optional<double> work_to_stop;       // [J] int F_e dz from contact to the stop (or z = s)
  std::optional<double> speed_at_end_stop;  // [m/s] bottomed out: the speed that hits the stop
  std::optional<double> contact_time;       // [s]
  bool bottomed_out = false;
};

struct KinematicFigures {
  std::optional<double> peak_force;          // [N] max F_e
  std::optional<double> min_force;           // [N] min F_e
  std::optional<double> peak_gas_force;      // [N] max |F_gas|, the relay's input
  std::optional<double> peak_pressure_C;     // [Pa]
  std::optional<double> peak_pressure_D;     // [Pa]
  std::optional<double> peak_temperature_C;  // [K] max T_C (the seals' limit)
  std::optional<double> peak_temperature_D;  // [K] max T_D
  // [J] loop integral of F_e dz of each cycle; empty when the run failed.
  std::vector<double> energy_per_cycle;
  int cycles = 0;  // [-] the drive's number of cycles (whatever the outcome)
};

// What the figure monitor measured over an impact, whatever the outcome.
struct ImpactMeasurements {
  double body_mass = 0;            // [kg] M
  double impact_speed = 0;         // [m/s] v0
  double moving_mass = 0;          // [kg] M + m
  bool stopped = false;            // the stop (zdot = 0 moving in) was reached
  double z_max = 0;                // [m] at the stop, or s when bottomed out
  double work_to_stop = 0;         // [J] absorber work up to the stop / end stop
  double end_speed = 0;            // [m/s] |zdot| at the end
  double peak_contact_force = 0;   // [N] max(F_gas + F_f)
  double peak_reaction_force = 0;  // [N] max F_e
  double peak_gas_force = 0;       // [N] max |F_gas|
  double peak_pressure = 0;        // [Pa]
  double peak_temperature_C = 0;   // [K]
  double peak_temperature_D = 0;   // [K]
  double duration = 0;             // [s]
};

struct KinematicMeasurements {
  double peak_force = 0, min_force = 0, peak_gas_force = 0;  // [N]
  double peak_pressure_C = 0, peak_pressure_D = 0;           // [Pa]
  double peak_temperature_C = 0, peak_temperature_D = 0;     // [K]
  std::vector<double> energy_per_cycle;                      // [J] completed cycles
  int cycles = 0;
};

// The rule of the table above.
ImpactFigures impact_figures(Outcome outcome, const ImpactMeasurements& m);
KinematicFigures kinematic_figures(Outcome outcome, const KinematicMeasurements& m);

}  // namespace paa
