#include "core/simulate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/check.h"
#include "core/cvode_integrator.h"
#include "core/fast_integrator.h"
#include "core/figure_monitor.h"
#include "core/time_events.h"

namespace paa {

namespace {

enum EventIndex : int { kEventRelay = 0, kEventBottom = 1, kEventStop = 2, kEventSeparation = 3 };

// The model with its discrete state, as the integrators see it.
class HybridSystem final : public OdeSystem {
 public:
  HybridSystem(const Model& model, const RelayController& relay, const double* y0)
      : model_(model), relay_(relay), ideal_relay_(relay.kind() == RelayController::Kind::kIdeal) {
    model_.state_scales(y0, scale_);
  }

  int size() const override { return model_.size(); }
  int num_events() const override { return model_.is_impact() ? 4 : 1; }
  bool rhs(double t, const double* y, double* ydot) const override {
    return model_.rhs(t, y, mode, ydot);
  }
  void scales(double* scale) const override { std::copy(scale_, scale_ + model_.size(), scale); }

  int event_components(int* index) const override {
    // Model::forces() reads the two gas states and, in an impact, z and zdot.
    index[0] = kGasC;
    index[1] = kGasD;
    if (!model_.is_impact()) return 2;
    index[2] = kPosition;
    index[3] = kVelocity;
    return 4;
  }

  void events(double t, const double* y, double* g) const override {
    fill(t, y, nullptr, g, nullptr);
  }
  void event_rates(double t, const double* y, const double* ydot, double* gdot) const override {
    fill(t, y, ydot, nullptr, gdot);
  }
  void events_and_rates(double t, const double* y, const double* ydot, double* g,
                        double* gdot) const override {
    fill(t, y, ydot, g, gdot);
  }

  double gas_force(double t, const double* y) const { return model_.forces(t, y, mode).F_gas; }

  Mode mode;

 private:
  // The event functions (g) and their rates (gdot, from ydot), either may be null, on one
  // evaluation of the forces.
  void fill(double t, const double* y, const double* ydot, double* g, double* gdot) const {
    ForceRates rates;
    const ForceState f = model_.forces(t, y, ydot, mode, 0, gdot ? &rates : nullptr);
    if (g) {
      g[kEventRelay] = ideal_relay_ ? relay_.event_function(f.F_gas) : -1.0;
      if (model_.is_impact()) {
        g[kEventBottom] = f.z - model_.device().geometry.stroke;
        g[kEventStop] = mode.friction_sign > 0 ? -f.zdot : -f.z;
        g[kEventSeparation] = -(f.F_gas + f.F_friction);
      }
    }
    if (gdot) {
      const double F_gas_rate = rates.dF_gas;
      gdot[kEventRelay] = ideal_relay_ ? relay_.event_rate(f.F_gas, F_gas_rate) : 0.0;
      if (model_.is_impact()) {
        gdot[kEventBottom] = ydot[kPosition];
        gdot[kEventStop] = mode.friction_sign > 0 ? -ydot[kVelocity] : -ydot[kPosition];
        gdot[kEventSeparation] = -(F_gas_rate + model_.friction_rate(ydot, mode));
      }
    }
  }

  const Model& model_;
  const RelayController& relay_;
  bool ideal_relay_;
  double scale_[16];
};

Status status_of(FailureKind kind) {
  return kind == FailureKind::kWorkBudget ? Status::kWorkBudgetExceeded
                                          : Status::kIntegratorFailure;
}

}  // namespace

SimulationResult simulate(const Scenario& sc, const SimulationOptions& opt, Trajectory* traj) {
  // A Device built in code (user input is checked by config.h before it gets here).
  if (const std::string why = validate(sc.device); !why.empty())
    PAA_CHECK(false, "simulate: invalid device: " + why);
  SimulationResult res;
  const Model model(sc.device, sc.effects, sc.options, sc.drive);
  const bool impact = model.is_impact();
  res.impact = impact;
  const int n = model.size();
  const KinematicMotion* motion = model.motion();
  const double t0 = impact ? 0.0 : motion->start_time();
  const double t_end = impact ? sc.drive.impact.max_time : motion->end_time();
  res.t_start = res.t_end = t0;
  auto finish_failed = [&](Status status, std::string message) {
    res.status = status;
    res.message = std::move(message);
    res.outcome = outcome_of(res.status, impact, res.impact_end);
    res.kinematic_figures.cycles = impact ? 0 : static_cast<int>(motion->cycle_bounds().size()) - 1;
    return res;
  };
  // A drive that never ends (or ends before it starts) has no run: the loop needs a finite end.
  if (!(std::isfinite(t0) && std::isfinite(t_end) && t_end > t0))
    return finish_failed(Status::kNonPhysical, "the drive's time span [" + std::to_string(t0) +
                                                   ", " + std::to_string(t_end) +
                                                   "] s is empty or not finite");

  double y[16] = {};
  if (std::string why; !model.initial_state(sc.initial, t0, y, &why))
    return finish_failed(Status::kNonPhysical, why);
  const bool has_valve = sc.device.valve_area > 0.0;
  // The valve_delay effect (core/effects.h: its hook is the controller) adds to the dead time.
  constexpr int kValveDelay = effect_parameter("valve_delay.delay");
  // The relay's settings (scalars only: nothing allocates); an impact's threshold from the
  // schedule at the measured speed.
  Controller settings;
  settings.force_ref =
      impact ? scheduled_force_ref(sc.controller, sc.drive.impact.speed) : sc.controller.force_ref;
  settings.hysteresis = sc.controller.hysteresis;
  settings.sample_period = sc.controller.sample_period;
  settings.delay = sc.controller.delay;
  settings.min_dwell = sc.controller.min_dwell;
  RelayController relay(settings, sc.controller.delay + sc.effects[kValveDelay], has_valve,
                        has_valve && sc.valve_replay ? &*sc.valve_replay : nullptr);
  HybridSystem sys(model, relay, y);
  std::optional<FastIntegrator> fast;
  std::optional<CvodeIntegrator> cvode;
  Integrator* integ;
  if (opt.integrator == IntegratorKind::kFast) {
    integ = &fast.emplace(sys, opt.settings);
  } else {
    CvodeSettings cs;
    cs.adams = opt.cvode_adams;
    integ = &cvode.emplace(sys, opt.settings, cs);
  }
  res.mass_start = y[kMassC] + y[kMassD];
  res.energy_start = model.internal_energy(t0, y, sys.mode);

  DriveEvents drive(motion, sc.drive.kind);
  FigureMonitor monitor(model);
  TrajectoryRecorder recorder(traj, model, opt.output_times, opt.output_interval, t0, t_end);

  // The step size each valve state last allowed: a restart after a switch resumes with the
  // one last used in the new state (valve-open phases are fast, closed ones slow).
  double step_hint[2] = {0.0, 0.0};
  long switches_seen = 0;
  // After the controller acted at t: follow its valve (true when it moved: a restart).
  auto follow_valve = [&](double t) {
    if (relay.switches() == switches_seen) return false;
    for (; switches_seen < relay.switches(); ++switches_seen) recorder.valve_switch(t);
    const bool open = relay.valve_open();
    if (open == sys.mode.valve_open) return true;  // switched and back at the same instant
    step_hint[sys.mode.valve_open ? 1 : 0] = integ->step_proposal();
    if (step_hint[open ? 1 : 0] > 0.0) integ->set_step_proposal(step_hint[open ? 1 : 0]);
    sys.mode.valve_open = open;
    return true;
  };

  relay.start(t0, sys.gas_force(t0, y));  // the relay may open at t0: the run starts so
  for (; switches_seen < relay.switches(); ++switches_seen) recorder.valve_switch(t0);
  sys.mode.valve_open = relay.valve_open();
  sys.mode.drive_segment = drive.segment();
  integ->reset(t0, y);
  recorder.start(t0, y, sys.mode, relay.command());
  monitor.start(
      t0, y, sys.mode,
      impact ? 1 : model.direction_over(t0, std::min(t_end, drive.next_knot()), sys.mode));

  ImpactMeasurements impact_m;
  impact_m.body_mass = model.body_mass();
  impact_m.impact_speed = model.impact_speed();
  impact_m.moving_mass = model.body_mass() + model.piston_mass();
  const double eps_t = 1e-12;  // [s] time events within this of a step's end are due there
  // The loop ends on an impact end, the drive's end, a failure, or when it stops advancing:
  // a run of kStop returns without progress longer than any legitimate pile of time events.
  constexpr int kMaxStalls = 1000;
  int stalls = 0;
  double t = t0;
  bool done = false;

  while (!done) {
    if (relay.switches() > opt.max_valve_switches) {
      res.status = Status::kTooManySwitches;
      res.message = "more than " + std::to_string(opt.max_valve_switches) +
                    " valve switches (the relay chatters)";
      break;
    }
    const double t_stop = std::min({t_end, drive.next_knot(), relay.next_time()});
    const StepResult r = integ->step(t_stop);
    if (r == StepResult::kFailure) {
      res.status = status_of(integ->failure_kind());
      res.message = integ->failure_reason();
      std::copy(integ->y(), integ->y() + n, y);  // the last state reached
      break;
    }
    const double t_before = t;
    t = integ->t();
    monitor.step(*integ, sys.mode);
    recorder.step(*integ, sys.mode, relay.command());
    if (r == StepResult::kStep) continue;
    std::copy(integ->y(), integ->y() + n, y);  // the state the events below act on

    if (r == StepResult::kRoot) {
      const int event = integ->root_index();
      if (event == kEventRelay) {
        relay.on_threshold(t);
        follow_valve(t);
      } else if (event == kEventBottom) {
        impact_m.z_max = sc.device.geometry.stroke;
        impact_m.work_to_stop = y[kWorkGas] + y[kWorkFriction];
        impact_m.end_speed = std::abs(y[kVelocity]);
        res.impact_end = ImpactEnd::kBottomedOut;
        done = true;
      } else if (event == kEventStop && sys.mode.friction_sign > 0) {
        impact_m.stopped = true;
        impact_m.z_max = y[kPosition];
        impact_m.work_to_stop = y[kWorkGas] + y[kWorkFriction];
        y[kVelocity] = 0.0;
        if (sys.gas_force(t, y) <= model.parameter(kPFriction)) {
          res.impact_end = ImpactEnd::kAtRest;  // static friction holds the rod
          done = true;
        } else if (y[kPosition] <= 0.0) {
          res.impact_end = ImpactEnd::kReturned;  // it never entered (v0 ~ 0)
          done = true;
        } else {
          sys.mode.friction_sign = -1;
        }
      } else if (event == kEventStop) {
        res.impact_end = ImpactEnd::kReturned;
        done = true;
      } else if (event == kEventSeparation) {
        res.impact_end = ImpactEnd::kSeparated;
        done = true;
      }
      // Every root changes an event function or the right-hand side: restart there.
      if (!done) integ->reset(t, y);
      continue;
    }

    // kStop: the time events due at t.
    stalls = t > t_before ? 0 : stalls + 1;
    if (stalls > kMaxStalls) {
      res.status = Status::kIntegratorFailure;
      res.message = "the event loop stopped advancing at t = " + std::to_string(t) + " s";
      break;
    }
    const DriveEvents::Passed passed = drive.pass(t, eps_t);
    for (int k = 0; k < passed.cycles_ended; ++k) monitor.cycle_end(y);
    sys.mode.drive_segment = drive.segment();
    const bool command_before = relay.command();
    relay.on_time(t, eps_t, sys.gas_force(t, y));
    // A command changed without the valve (a dead time) changes the ideal relay's event
    // function: a restart as well.
    const bool command_moved = relay.command() != command_before;
    const bool valve_moved = follow_valve(t);
    if (t >= t_end - eps_t) {
      if (impact) res.impact_end = ImpactEnd::kTimeLimit;
      break;
    }
    if (passed.restart || valve_moved || command_moved) integ->reset(t, y);
  }

  res.t_end = t;
  recorder.finish(t, y, sys.mode, relay.command());
  res.stats = integ->stats();
  res.valve_switches = relay.switches();
  res.mass_end = y[kMassC] + y[kMassD];
  res.energy_end = model.internal_energy(t, y, sys.mode);
  res.work_gas = y[kWorkGas];
  res.work_friction = y[kWorkFriction];
  res.heat = y[kHeat];
  if (res.ok()) {
    // Final guard: a figure that is not finite is a numerical failure, never a table entry.
    if (!(monitor.finite() && std::isfinite(res.energy_end) && std::isfinite(res.mass_end))) {
      res.status = Status::kIntegratorFailure;
      res.message = "non-finite figure";
    }
  }
  res.outcome = outcome_of(res.status, impact, res.impact_end);
  if (impact) {
    // The speed at the end (bottomed out: the one that hit the stop, set there).
    if (res.impact_end != ImpactEnd::kBottomedOut) impact_m.end_speed = std::abs(y[kVelocity]);
    impact_m.duration = t - t0;
    monitor.measure(&impact_m);
    res.impact_figures = impact_figures(res.outcome, impact_m);
  } else {
    KinematicMeasurements km;
    monitor.measure(&km);
    km.cycles = static_cast<int>(motion->cycle_bounds().size()) - 1;
    res.kinematic_figures = kinematic_figures(res.outcome, km);
  }
  return res;
}

}  // namespace paa
