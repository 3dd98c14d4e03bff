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

// The model with its discrete state, as the integrators see it. The model and the relay are
// borrowed: both must outlive the system (simulate() owns all three, EventLoop holds them).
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

  double gas_force(double t, const double* y) const {
    return model_.gas_forces(t, y, nullptr, mode, nullptr).F_gas;
  }

  Mode mode;

 private:
  // The event functions (g) and their rates (gdot, from ydot), either may be null, on one
  // evaluation of the forces.
  void fill(double t, const double* y, const double* ydot, double* g, double* gdot) const {
    ForceRates rates;
    // A kinematic run's one event (the relay's) reads F_gas only: no friction.
    ForceRates* const r = gdot ? &rates : nullptr;
    const ForceState f = model_.is_impact() ? model_.forces(t, y, ydot, mode, 0, r)
                                            : model_.gas_forces(t, y, ydot, mode, r);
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
        gdot[kEventSeparation] = -(F_gas_rate + model_.friction_rate(y, ydot, mode));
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

// The relay's settings (scalars only: nothing allocates); an impact's threshold from the
// schedule at the measured speed.
Controller relay_settings(const Scenario& sc, bool impact) {
  Controller settings;
  settings.force_ref =
      impact ? scheduled_force_ref(sc.controller, sc.drive.impact.speed) : sc.controller.force_ref;
  settings.hysteresis = sc.controller.hysteresis;
  settings.sample_period = sc.controller.sample_period;
  settings.delay = sc.controller.delay;
  settings.min_dwell = sc.controller.min_dwell;
  return settings;
}

// The valve_delay effect (core/effects.h: its hook is the controller) adds to the dead time.
double relay_dead_time(const Scenario& sc) {
  constexpr int kValveDelay = effect_parameter("valve_delay.delay");
  return sc.controller.delay + sc.effects[kValveDelay];
}

// One run's event loop: the integrator between the time events (drive knots, the relay's
// sampling and dead-time instants) and the roots of the event functions (relay threshold,
// bottom, stop, separation), the discrete state changed at each, the figures monitored and the
// trajectory recorded. Lifetimes: every reference and pointer given to the constructor (the
// scenario, options, model, the state y, the trajectory and the result) must outlive the loop.
class EventLoop {
 public:
  EventLoop(const Scenario& sc, const SimulationOptions& opt, const Model& model, double t0,
            double t_end, double* y, Trajectory* traj, SimulationResult* res)
      : sc_(sc),
        opt_(opt),
        model_(model),
        impact_(model.is_impact()),
        n_(model.size()),
        t0_(t0),
        t_end_(t_end),
        y_(y),
        res_(*res),
        relay_(relay_settings(sc, impact_), relay_dead_time(sc), sc.device.valve_area > 0.0,
               sc.device.valve_area > 0.0 && sc.valve_replay ? &*sc.valve_replay : nullptr),
        sys_(model, relay_, y),
        integ_(make_integrator()),
        drive_(model.motion(), sc.drive.kind),
        monitor_(model),
        recorder_(traj, model, opt.output_times, opt.output_interval, t0, t_end),
        t_(t0) {
    res_.mass_start = y_[kMassC] + y_[kMassD];
    res_.energy_start = model.internal_energy(t0, y_, sys_.mode);
  }

  // Runs to an impact end, the drive's end, a failure or a stall.
  void run();
  // The end state, the counters and the figures into the result.
  void finish();

 private:
  Integrator* make_integrator();
  void start();
  bool follow_valve(double t);
  // Restarts the integrator at (t_, y_) in the current mode (and records it).
  void restart();
  // A root at t_: the event's change of the discrete state; true when the run ends there.
  bool on_root(int event);
  // kStop at t_ (the step began at t_before): the time events due; false when the run ends.
  bool on_time_events(double t_before);

  static constexpr double kEpsT = 1e-12;  // [s] time events within this of a step's end are due
  // A run of kStop returns without progress longer than any legitimate pile of time events.
  static constexpr int kMaxStalls = 1000;

  const Scenario& sc_;
  const SimulationOptions& opt_;
  const Model& model_;
  const bool impact_;
  const int n_;
  const double t0_, t_end_;
  double* const y_;  // the state the events act on (16 entries)
  SimulationResult& res_;
  RelayController relay_;
  HybridSystem sys_;
  std::optional<FastIntegrator> fast_;
  std::optional<CvodeIntegrator> cvode_;
  Integrator* integ_;
  DriveEvents drive_;
  FigureMonitor monitor_;
  TrajectoryRecorder recorder_;
  ImpactMeasurements impact_m_;
  // The step size each valve state last allowed: a restart after a switch resumes with the
  // one last used in the new state (valve-open phases are fast, closed ones slow).
  double step_hint_[2] = {0.0, 0.0};
  long switches_seen_ = 0;
  int stalls_ = 0;
  long steps_since_progress_ = 0;  // SimulationOptions::on_progress
  double t_;
};

Integrator* EventLoop::make_integrator() {
  if (opt_.integrator == IntegratorKind::kFast) return &fast_.emplace(sys_, opt_.settings);
  CvodeSettings cs;
  cs.adams = opt_.cvode_adams;
  return &cvode_.emplace(sys_, opt_.settings, cs);
}

// After the controller acted at t: follow its valve (true when it moved: a restart).
bool EventLoop::follow_valve(double t) {
  if (relay_.switches() == switches_seen_) return false;
  for (; switches_seen_ < relay_.switches(); ++switches_seen_) recorder_.valve_switch(t);
  const bool open = relay_.valve_open();
  if (open == sys_.mode.valve_open) return true;  // switched and back at the same instant
  step_hint_[sys_.mode.valve_open ? 1 : 0] = integ_->step_proposal();
  if (step_hint_[open ? 1 : 0] > 0.0) integ_->set_step_proposal(step_hint_[open ? 1 : 0]);
  sys_.mode.valve_open = open;
  return true;
}

void EventLoop::restart() {
  recorder_.restart(t_, sys_.mode);
  integ_->reset(t_, y_);
}

void EventLoop::start() {
  relay_.start(t0_, sys_.gas_force(t0_, y_));  // the relay may open at t0: the run starts so
  for (; switches_seen_ < relay_.switches(); ++switches_seen_) recorder_.valve_switch(t0_);
  sys_.mode.valve_open = relay_.valve_open();
  sys_.mode.drive_segment = drive_.segment();
  restart();  // t_ is t0_
  recorder_.start(t0_, y_, sys_.mode, relay_.command());
  monitor_.start(
      t0_, y_, sys_.mode,
      impact_ ? 1 : model_.direction_over(t0_, std::min(t_end_, drive_.next_knot()), sys_.mode));
  impact_m_.body_mass = model_.body_mass();
  impact_m_.impact_speed = model_.impact_speed();
  impact_m_.moving_mass = model_.body_mass() + model_.piston_mass();
}

bool EventLoop::on_root(int event) {
  double* const y = y_;
  if (event == kEventRelay) {
    relay_.on_threshold(t_);
    follow_valve(t_);
    return false;
  }
  if (event == kEventBottom) {
    impact_m_.z_max = sc_.device.geometry.stroke;
    impact_m_.work_to_stop = y[kWorkGas] + y[kWorkFriction];
    impact_m_.end_speed = std::abs(y[kVelocity]);
    res_.impact_end = ImpactEnd::kBottomedOut;
    return true;
  }
  if (event == kEventStop && sys_.mode.friction_sign > 0) {
    impact_m_.stopped = true;
    impact_m_.z_max = y[kPosition];
    impact_m_.work_to_stop = y[kWorkGas] + y[kWorkFriction];
    y[kVelocity] = 0.0;
    if (sys_.gas_force(t_, y) <= model_.static_friction()) {
      res_.impact_end = ImpactEnd::kAtRest;  // static friction holds the rod
      return true;
    }
    if (y[kPosition] <= 0.0) {
      res_.impact_end = ImpactEnd::kReturned;  // it never entered (v0 ~ 0)
      return true;
    }
    sys_.mode.friction_sign = -1;
    return false;
  }
  if (event == kEventStop) {
    res_.impact_end = ImpactEnd::kReturned;
    return true;
  }
  if (event == kEventSeparation) {
    res_.impact_end = ImpactEnd::kSeparated;
    return true;
  }
  return false;
}

bool EventLoop::on_time_events(double t_before) {
  stalls_ = t_ > t_before ? 0 : stalls_ + 1;
  if (stalls_ > kMaxStalls) {
    res_.status = Status::kIntegratorFailure;
    res_.message = "the event loop stopped advancing at t = " + std::to_string(t_) + " s";
    return false;
  }
  const DriveEvents::Passed passed = drive_.pass(t_, kEpsT);
  for (int k = 0; k < passed.cycles_ended; ++k) monitor_.cycle_end(y_);
  sys_.mode.drive_segment = drive_.segment();
  const bool command_before = relay_.command();
  relay_.on_time(t_, kEpsT, sys_.gas_force(t_, y_));
  // A command changed without the valve (a dead time) changes the ideal relay's event
  // function: a restart as well.
  const bool command_moved = relay_.command() != command_before;
  const bool valve_moved = follow_valve(t_);
  if (t_ >= t_end_ - kEpsT) {
    if (impact_) res_.impact_end = ImpactEnd::kTimeLimit;
    return false;
  }
  if (passed.restart || valve_moved || command_moved) restart();
  return true;
}

void EventLoop::run() {
  start();
  for (;;) {
    if (relay_.switches() > opt_.max_valve_switches) {
      res_.status = Status::kTooManySwitches;
      res_.message = "more than " + std::to_string(opt_.max_valve_switches) +
                     " valve switches (the relay chatters)";
      return;
    }
    const double t_stop = std::min({t_end_, drive_.next_knot(), relay_.next_time()});
    const StepResult r = integ_->step(t_stop);
    if (r == StepResult::kFailure) {
      res_.status = status_of(integ_->failure_kind());
      res_.message = integ_->failure_reason();
      std::copy(integ_->y(), integ_->y() + n_, y_);  // the last state reached
      return;
    }
    const double t_before = t_;
    t_ = integ_->t();
    if (opt_.on_progress && ++steps_since_progress_ >= kProgressSteps) {
      steps_since_progress_ = 0;
      // The run ends at its time span's end or at its work budget, whichever comes first.
      const IntegratorStats st = integ_->stats();
      const double budget =
          std::max(static_cast<double>(st.steps + st.rejected_steps) /
                       static_cast<double>(std::max(1L, opt_.settings.max_steps)),
                   static_cast<double>(st.rhs_evaluations) /
                       static_cast<double>(std::max(1L, opt_.settings.max_rhs_evaluations)));
      opt_.on_progress(std::clamp(std::max((t_ - t0_) / (t_end_ - t0_), budget), 0.0, 1.0));
    }
    monitor_.step(*integ_, sys_.mode);
    recorder_.step(*integ_, sys_.mode, relay_.command());
    if (r == StepResult::kStep) continue;
    std::copy(integ_->y(), integ_->y() + n_, y_);  // the state the events below act on
    if (r == StepResult::kRoot) {
      if (on_root(integ_->root_index())) return;
      // Every root changes an event function or the right-hand side: restart there.
      restart();
      continue;
    }
    if (!on_time_events(t_before)) return;
  }
}

void EventLoop::finish() {
  const double t = t_;
  const double* const y = y_;
  res_.t_end = t;
  recorder_.finish(t, y, sys_.mode, relay_.command());
  res_.stats = integ_->stats();
  res_.valve_switches = relay_.switches();
  res_.mass_end = y[kMassC] + y[kMassD];
  res_.energy_end = model_.internal_energy(t, y, sys_.mode);
  res_.work_gas = y[kWorkGas];
  res_.work_friction = y[kWorkFriction];
  res_.heat = y[kHeat];
  res_.wall_energy = model_.wall_energy(y);
  if (res_.ok()) {
    // Final guard: a figure that is not finite is a numerical failure, never a table entry.
    if (!(monitor_.finite() && std::isfinite(res_.energy_end) && std::isfinite(res_.mass_end))) {
      res_.status = Status::kIntegratorFailure;
      res_.message = "non-finite figure";
    }
  }
  res_.outcome = outcome_of(res_.status, impact_, res_.impact_end);
  if (impact_) {
    // The speed at the end (bottomed out: the one that hit the stop, set there).
    if (res_.impact_end != ImpactEnd::kBottomedOut) impact_m_.end_speed = std::abs(y[kVelocity]);
    impact_m_.duration = t - t0_;
    monitor_.measure(&impact_m_);
    res_.impact_figures = impact_figures(res_.outcome, impact_m_);
  } else {
    KinematicMeasurements km;
    monitor_.measure(&km);
    km.cycles = static_cast<int>(model_.motion()->cycle_bounds().size()) - 1;
    res_.kinematic_figures = kinematic_figures(res_.outcome, km);
  }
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
  EventLoop loop(sc, opt, model, t0, t_end, y, traj, &res);
  loop.run();
  loop.finish();
  return res;
}

}  // namespace paa
