#include "core/figures.h"

namespace paa {

Outcome outcome_of(Status status, bool impact, ImpactEnd end) {
  switch (status) {
    case Status::kOk:
      break;
    case Status::kIntegratorFailure:
      return Outcome::kIntegratorFailure;
    case Status::kTooManySwitches:
      return Outcome::kTooManySwitches;
    case Status::kNonPhysical:
      return Outcome::kNonPhysical;
    case Status::kWorkBudgetExceeded:
      return Outcome::kWorkBudgetExceeded;
  }
  if (!impact) return Outcome::kCompleted;
  switch (end) {
    case ImpactEnd::kSeparated:
      return Outcome::kSeparated;
    case ImpactEnd::kReturned:
      return Outcome::kReturned;
    case ImpactEnd::kAtRest:
      return Outcome::kAtRest;
    case ImpactEnd::kBottomedOut:
      return Outcome::kBottomedOut;
    case ImpactEnd::kTimeLimit:
      return Outcome::kTimeLimit;
    case ImpactEnd::kNone:
      break;
  }
  // An impact with status ok always has an end (simulate.cpp sets one): a programmer error.
  return Outcome::kIntegratorFailure;
}

bool is_failure(Outcome outcome) {
  return outcome == Outcome::kIntegratorFailure || outcome == Outcome::kTooManySwitches ||
         outcome == Outcome::kNonPhysical || outcome == Outcome::kWorkBudgetExceeded;
}

bool stopped_the_body(Outcome outcome) {
  return outcome == Outcome::kSeparated || outcome == Outcome::kReturned ||
         outcome == Outcome::kAtRest;
}

ImpactFigures impact_figures(Outcome outcome, const ImpactMeasurements& m) {
  ImpactFigures f;
  f.bottomed_out = outcome == Outcome::kBottomedOut;
  if (f.bottomed_out) {
    f.stroke_used = m.z_max;  // = s
    f.work_to_stop = m.work_to_stop;
    f.speed_at_end_stop = m.end_speed;
    return f;
  }
  if (outcome == Outcome::kTimeLimit) {
    if (m.stopped) {
      f.stroke_used = m.z_max;
      f.work_to_stop = m.work_to_stop;
    }
    return f;
  }
  if (!stopped_the_body(outcome)) return f;  // failed (or not an impact)
  const double kinetic = 0.5 * m.body_mass * m.impact_speed * m.impact_speed;  // [J]
  const double v_r = outcome == Outcome::kAtRest ? 0.0 : m.end_speed;
  f.stroke_used = m.z_max;
  f.work_to_stop = m.work_to_stop;
  f.peak_deceleration = m.peak_contact_force / m.moving_mass;
  f.peak_force = m.peak_reaction_force;
  f.peak_gas_force = m.peak_gas_force;
  f.peak_pressure = m.peak_pressure;
  f.peak_temperature_C = m.peak_temperature_C;
  f.peak_temperature_D = m.peak_temperature_D;
  f.contact_time = m.duration;
  f.rebound_speed = v_r;
  f.dissipated_energy = 0.5 * m.body_mass * (m.impact_speed * m.impact_speed - v_r * v_r);
  if (kinetic > 0.0) f.absorbed_fraction = *f.dissipated_energy / kinetic;
  if (m.peak_reaction_force > 0.0 && m.z_max > 0.0)
    f.force_stroke_efficiency = kinetic / (m.peak_reaction_force * m.z_max);
  return f;
}

KinematicFigures kinematic_figures(Outcome outcome, const KinematicMeasurements& m) {
  KinematicFigures f;
  f.cycles = m.cycles;
  if (outcome != Outcome::kCompleted) return f;
  f.peak_force = m.peak_force;
  f.min_force = m.min_force;
  f.peak_gas_force = m.peak_gas_force;
  f.peak_pressure_C = m.peak_pressure_C;
  f.peak_pressure_D = m.peak_pressure_D;
  f.peak_temperature_C = m.peak_temperature_C;
  f.peak_temperature_D = m.peak_temperature_D;
  f.energy_per_cycle = m.energy_per_cycle;
  return f;
}

}  // namespace paa
