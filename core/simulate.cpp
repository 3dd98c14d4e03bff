#include "core/simulate.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/cvode_integrator.h"
#include "core/fast_integrator.h"

namespace paa {

const char* status_name(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kIntegratorFailure:
      return "integrator failure";
    case Status::kTooManySwitches:
      return "too many valve switches";
    case Status::kNonPhysical:
      return "non-physical state";
  }
  return "unknown";
}

const char* impact_end_name(ImpactEnd end) {
  switch (end) {
    case ImpactEnd::kNone:
      return "none";
    case ImpactEnd::kSeparated:
      return "separated";
    case ImpactEnd::kReturned:
      return "returned to z = 0";
    case ImpactEnd::kAtRest:
      return "at rest";
    case ImpactEnd::kBottomedOut:
      return "bottomed out";
    case ImpactEnd::kTimeLimit:
      return "time limit";
  }
  return "unknown";
}

namespace {

enum EventIndex : int { kEventRelay = 0, kEventBottom = 1, kEventStop = 2, kEventSeparation = 3 };

// The model with its discrete state, as the integrators see it.
class HybridSystem final : public OdeSystem {
 public:
  HybridSystem(const Model& model, const Controller& controller, bool ideal_relay, const double* y0)
      : model_(model), controller_(controller), ideal_relay_(ideal_relay) {
    model_.state_scales(y0, scale_);
  }

  int size() const override { return model_.size(); }
  int num_events() const override { return model_.is_impact() ? 4 : 1; }
  bool rhs(double t, const double* y, double* ydot) const override {
    return model_.rhs(t, y, mode, ydot);
  }
  void scales(double* scale) const override { std::copy(scale_, scale_ + model_.size(), scale); }

  // F_gas and the pressures of a state (the cheap part of Model::observe).
  double gas_force(double t, const double* y) const { return model_.forces(t, y, mode).F_gas; }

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
    const ForceState o = model_.forces(t, y, mode);
    if (ideal_relay_) {
      // eq (23): the relay on F_c = |F_gas|, with hysteresis dF.
      const double F_c = std::abs(o.F_gas);
      g[kEventRelay] = command ? (controller_.force_ref - controller_.hysteresis) - F_c
                               : F_c - (controller_.force_ref + controller_.hysteresis);
    } else {
      g[kEventRelay] = -1.0;
    }
    if (model_.is_impact()) {
      g[kEventBottom] = o.z - model_.device().geometry.stroke;
      g[kEventStop] = mode.friction_sign > 0 ? -o.zdot : -o.z;
      g[kEventSeparation] = -(o.F_gas + o.F_friction);
    }
  }

  Mode mode;
  bool command = false;  // the controller's command (the valve may follow late)

 private:
  const Model& model_;
  Controller controller_;
  bool ideal_relay_;
  double scale_[16];
};

// Running extremum of a scalar along the solution, with interior extrema located inside
// a step from the sign change of its derivative (golden section on the interpolant).
struct Extremum {
  double max = -std::numeric_limits<double>::infinity();
  double min = std::numeric_limits<double>::infinity();
  void add(double v) {
    max = std::max(max, v);
    min = std::min(min, v);
  }
};

}  // namespace

SimulationResult simulate(const Scenario& sc, const SimulationOptions& opt, Trajectory* traj) {
  if (const std::string why = validate(sc.device); !why.empty())
    throw std::invalid_argument("simulate: invalid device: " + why);
  SimulationResult res;
  const Model model(sc.device, sc.effects, sc.options, sc.drive);
  const bool impact = model.is_impact();
  res.impact = impact;
  const int n = model.size();
  const KinematicMotion* motion = model.motion();
  const double t0 = impact ? 0.0 : motion->start_time();
  const double t_end = impact ? sc.drive.impact.max_time : motion->end_time();
  res.t_start = t0;

  double y[16] = {};
  try {
    model.initial_state(sc.initial, t0, y);
  } catch (const std::invalid_argument& e) {
    res.status = Status::kNonPhysical;
    res.message = e.what();
    return res;
  }
  const bool has_valve = sc.device.valve_area > 0.0;
  const bool replay = has_valve && sc.valve_replay.has_value();
  const bool sampled = has_valve && !replay && sc.controller.sample_period > 0.0;
  const bool ideal = has_valve && !replay && !sampled;
  const double delay = sc.controller.delay + sc.effects.valve_delay;
  const double T_s = sc.controller.sample_period;

  HybridSystem sys(model, sc.controller, ideal, y);
  std::unique_ptr<Integrator> integ;
  if (opt.integrator == IntegratorKind::kFast) {
    integ = std::make_unique<FastIntegrator>(sys, opt.settings);
  } else {
    CvodeSettings cs;
    cs.adams = opt.cvode_adams;
    integ = std::make_unique<CvodeIntegrator>(sys, opt.settings, cs);
  }

  res.mass_start = y[kMassC] + y[kMassD];
  res.energy_start = model.internal_energy(t0, y, sys.mode);

  // --- controller state -------------------------------------------------------------------
  std::deque<std::pair<double, bool>> pending;  // valve transitions after the dead time
  bool need_reset = false;
  // The step size that suited each valve state: a restart after a switch resumes with the
  // one last used in the new state (valve-open phases are fast, closed ones slow).
  double step_hint[2] = {0.0, 0.0};
  auto apply_valve = [&](double t, bool open) {
    if (open == sys.mode.valve_open) return;
    step_hint[sys.mode.valve_open ? 1 : 0] = integ->step_proposal();
    if (step_hint[open ? 1 : 0] > 0.0) integ->set_step_proposal(step_hint[open ? 1 : 0]);
    sys.mode.valve_open = open;
    ++res.valve_switches;
    if (traj) traj->switch_times.push_back(t);
    need_reset = true;
  };
  auto command_change = [&](double t, bool open) {
    if (open == sys.command) return;
    sys.command = open;
    if (delay > 0.0) {
      pending.emplace_back(t + delay, open);
    } else {
      apply_valve(t, open);
    }
  };
  auto relay_decision = [&](double t, const double* state) {
    // Sampled relay: decides on the state at the tick, holds until the next one.
    const double F_c = std::abs(sys.gas_force(t, state));
    if (F_c > sc.controller.force_ref + sc.controller.hysteresis) command_change(t, true);
    if (F_c < sc.controller.force_ref - sc.controller.hysteresis) command_change(t, false);
  };

  size_t replay_index = 0;
  if (replay) {
    const ValveSchedule& vs = *sc.valve_replay;
    while (replay_index < vs.t.size() && vs.t[replay_index] <= t0) {
      command_change(t0, vs.command[replay_index] != 0);
      ++replay_index;
    }
  }
  long tick = 0;
  if (sampled || ideal) {
    // The relay starts closed and opens at once if the force is already above threshold.
    relay_decision(t0, y);
    tick = 1;
  }
  need_reset = false;

  // --- time events ----------------------------------------------------------------------
  static const std::vector<double> kNoKnots;
  const std::vector<double>& knots = impact ? kNoKnots : motion->knots();
  const bool knots_discontinuous = !impact && sc.drive.kind == DriveKind::kTriangle;
  size_t knot_index = 0;
  std::vector<double> cycle_work;
  const std::vector<double>* cycle_bounds = impact ? nullptr : &motion->cycle_bounds();
  size_t cycle_index = 0;
  if (cycle_bounds) {
    cycle_work.push_back(0.0);
    cycle_index = 1;
  }

  // --- outputs --------------------------------------------------------------------------
  // Output times: the caller's list, or a uniform grid generated as the run goes (an impact's
  // end is not known in advance, so nothing is allocated for the whole time limit).
  const std::vector<double>& out_list = opt.output_times;
  const bool out_grid = traj && out_list.empty();
  const double out_dt =
      opt.output_interval > 0.0 ? opt.output_interval : (impact ? 1e-5 : (t_end - t0) / 2000.0);
  size_t out_index = 0;  // next entry of out_list, or next grid index
  auto next_output = [&](double* t_out) {
    if (!traj) return false;
    if (!out_grid) {
      if (out_index >= out_list.size()) return false;
      *t_out = out_list[out_index];
      return true;
    }
    const double snap = 1e-9 * out_dt;
    *t_out = t0 + static_cast<double>(out_index) * out_dt;
    if (*t_out > t_end - snap) {
      if (impact && *t_out > t_end) return false;
      // A kinematic run always ends with a sample at its last instant, once.
      if (out_index > 0 && t0 + static_cast<double>(out_index - 1) * out_dt >= t_end - snap)
        return false;
      *t_out = std::min(*t_out, t_end);
    }
    return true;
  };
  if (traj) {
    traj->samples.clear();
    traj->switch_times.clear();
    double t_out;
    while (next_output(&t_out) && t_out <= t0) ++out_index;
  }
  auto friction_of = [&](const ForceState& o, int sign) {
    // Friction over an interval with a constant direction of motion (sign), plus viscous.
    return model.params()[kPFriction] * sign + model.params()[kPViscous] * o.zdot;
  };
  const double mass_ratio =
      impact ? model.body_mass() / (model.body_mass() + model.params()[kPPistonMass]) : 1.0;
  const bool smoothed = sc.options.friction_smoothing_speed > 0.0;
  const bool inertia = !impact && model.params()[kPPistonMass] > 0.0;
  auto reaction_force = [&](double t, const double* state, const ForceState& o, int sign) {
    if (impact) return (o.F_gas + friction_of(o, sign)) * mass_ratio;
    if (smoothed || inertia) return model.observe(t, state, sys.mode).F_e;
    return o.F_gas + friction_of(o, sign);
  };
  auto record = [&](double t, const double* state) {
    const Observables o = model.observe(t, state, sys.mode);
    Sample s;
    s.t = t;
    s.z = o.z;
    s.zdot = o.zdot;
    s.F_e = o.F_e;
    s.F_gas = o.F_gas;
    s.p_C = o.p_C;
    s.p_D = o.p_D;
    s.T_C = o.T_C;
    s.T_D = o.T_D;
    s.m_C = o.m_C;
    s.m_D = o.m_D;
    s.valve = sys.mode.valve_open ? 1 : 0;
    s.command = sys.command ? 1 : 0;
    s.work_gas = state[kWorkGas];
    s.work_friction = state[kWorkFriction];
    s.heat = state[kHeat];
    s.internal_energy = model.internal_energy(t, state, sys.mode);
    traj->samples.push_back(s);
  };

  Extremum ext_pC, ext_pD, ext_Fe, ext_Fdec;
  double y_prev[16];
  std::copy(y, y + n, y_prev);
  auto direction = [&](double ta, double tb) {
    if (impact) return sys.mode.friction_sign;
    double z, zdot, zddot;
    motion->evaluate(0.5 * (ta + tb), &z, &zdot, &zddot);
    return zdot > 0.0 ? 1 : (zdot < 0.0 ? -1 : 0);
  };
  auto add_point = [&](double t, const double* state, int sign) {
    const ForceState o = model.forces(t, state, sys.mode);
    ext_pC.add(o.p_C);
    ext_pD.add(o.p_D);
    ext_Fe.add(reaction_force(t, state, o, sign));
    if (impact) ext_Fdec.add(o.F_gas + friction_of(o, sign));
  };
  // Interior extremum of a scalar s of the state on [ta, tb], where its rate ds/dt changes
  // sign: the zero of ds/dt located by the Illinois method on the interpolant (superlinear,
  // a handful of interpolations). `rate` maps (t, y, ydot) to ds/dt.
  auto refine = [&](double ta, double tb, double ra, double rb, auto&& rate) {
    double lo = ta, hi = tb;
    int side = 0;
    double ys[16], yds[16];
    const double tol = 1e-9 * (tb - ta);
    for (int it = 0; it < 60 && hi - lo > tol; ++it) {
      double tm = hi - rb * (hi - lo) / (rb - ra);
      if (!(tm > lo && tm < hi)) tm = 0.5 * (lo + hi);
      integ->interpolate(tm, ys, yds);
      const double rm = rate(tm, ys, yds);
      if (rm == 0.0) return tm;
      if ((rm > 0.0) == (rb > 0.0)) {
        hi = tm;
        rb = rm;
        if (side == 1) ra *= 0.5;
        side = 1;
      } else {
        lo = tm;
        ra = rm;
        if (side == -1) rb *= 0.5;
        side = -1;
      }
    }
    return 0.5 * (lo + hi);
  };
  auto process_interval = [&](double ta, double tb) {
    const double* yb = integ->y();
    const int sign = direction(ta, tb);
    add_point(tb, yb, sign);
    if (tb > ta) {
      double yda[16], ydb[16];
      integ->end_derivatives(yda, ydb);
      double dpCa, dpDa, dpCb, dpDb;
      model.pressure_rates(ta, y_prev, yda, sys.mode, &dpCa, &dpDa);
      model.pressure_rates(tb, yb, ydb, sys.mode, &dpCb, &dpDb);
      const ChamberGeometry& g = model.geometry();
      const double dFa = g.A1 * dpCa - g.AD * dpDa, dFb = g.A1 * dpCb - g.AD * dpDb;
      auto at = [&](double t) {
        double ys[16];
        integ->interpolate(t, ys, nullptr);
        add_point(t, ys, sign);
      };
      const double A1 = g.A1, AD = g.AD;
      auto rate_pC = [&](double t, const double* s, const double* sd) {
        double a, b;
        model.pressure_rates(t, s, sd, sys.mode, &a, &b);
        return a;
      };
      auto rate_pD = [&](double t, const double* s, const double* sd) {
        double a, b;
        model.pressure_rates(t, s, sd, sys.mode, &a, &b);
        return b;
      };
      auto rate_F = [&](double t, const double* s, const double* sd) {
        double a, b;
        model.pressure_rates(t, s, sd, sys.mode, &a, &b);
        return A1 * a - AD * b;
      };
      if (dpCa > 0.0 && dpCb < 0.0) at(refine(ta, tb, dpCa, dpCb, rate_pC));
      if (dpDa > 0.0 && dpDb < 0.0) at(refine(ta, tb, dpDa, dpDb, rate_pD));
      if ((dFa > 0.0 && dFb < 0.0) || (dFa < 0.0 && dFb > 0.0))
        at(refine(ta, tb, dFa, dFb, rate_F));
    }
    if (traj) {
      double t_out;
      while (next_output(&t_out) && t_out <= tb) {
        double ys[16];
        integ->interpolate(t_out, ys, nullptr);
        record(t_out, ys);
        ++out_index;
      }
    }
    std::copy(yb, yb + n, y_prev);
  };

  if (knots_discontinuous) sys.mode.drive_segment = 0;
  integ->reset(t0, y);
  if (traj) record(t0, y);
  add_point(t0, y, impact ? 1 : direction(t0, knots.empty() ? t_end : knots.front()));

  const double v0 = model.impact_speed();
  const double M = model.body_mass();
  const double kinetic0 = 0.5 * M * v0 * v0;
  ImpactFigures& fig = res.impact_figures;
  bool done = false;
  double t = t0;
  const double eps_t = 1e-12;

  while (!done) {
    if (res.valve_switches > opt.max_valve_switches) {
      res.status = Status::kTooManySwitches;
      res.message = "more than " + std::to_string(opt.max_valve_switches) +
                    " valve switches (the relay chatters)";
      break;
    }
    double t_stop = t_end;
    if (knot_index < knots.size()) t_stop = std::min(t_stop, knots[knot_index]);
    if (sampled) t_stop = std::min(t_stop, t0 + tick * T_s);
    if (!pending.empty()) t_stop = std::min(t_stop, pending.front().first);
    if (replay && replay_index < sc.valve_replay->t.size())
      t_stop = std::min(t_stop, sc.valve_replay->t[replay_index]);

    const StepResult r = integ->step(t_stop);
    if (r == StepResult::kFailure) {
      res.status = Status::kIntegratorFailure;
      res.message = integ->failure_reason();
      break;
    }
    const double ta = integ->t_previous();
    t = integ->t();
    process_interval(ta, t);
    std::copy(integ->y(), integ->y() + n, y);
    need_reset = false;

    if (r == StepResult::kRoot) {
      const int event = integ->root_index();
      if (event == kEventRelay) {
        command_change(t, !sys.command);
      } else if (event == kEventBottom) {
        fig.bottomed_out = true;
        fig.speed_at_end_stop = y[kVelocity];
        fig.stroke_used = sc.device.geometry.stroke;
        fig.work_to_stop = y[kWorkGas] + y[kWorkFriction];
        res.impact_end = ImpactEnd::kBottomedOut;
        done = true;
      } else if (event == kEventStop && sys.mode.friction_sign > 0) {
        fig.stroke_used = y[kPosition];
        fig.work_to_stop = y[kWorkGas] + y[kWorkFriction];
        y[kVelocity] = 0.0;
        const double F_gas = sys.gas_force(t, y);
        if (F_gas <= model.params()[kPFriction]) {
          res.impact_end = ImpactEnd::kAtRest;  // static friction holds the rod
          done = true;
        } else {
          sys.mode.friction_sign = -1;
          need_reset = true;
        }
      } else if (event == kEventStop) {
        res.impact_end = ImpactEnd::kReturned;
        done = true;
      } else if (event == kEventSeparation) {
        res.impact_end = ImpactEnd::kSeparated;
        done = true;
      }
      if (!done) integ->reset(t, y);
      continue;
    }
    if (r == StepResult::kStep) continue;

    // kStop: time events at t.
    while (knot_index < knots.size() && knots[knot_index] <= t + eps_t) {
      if (knots_discontinuous) need_reset = true;
      ++knot_index;
    }
    if (knots_discontinuous) sys.mode.drive_segment = static_cast<int>(knot_index);
    if (cycle_bounds) {
      while (cycle_index < cycle_bounds->size() && (*cycle_bounds)[cycle_index] <= t + eps_t) {
        cycle_work.push_back(y[kWorkGas] + y[kWorkFriction]);
        ++cycle_index;
      }
    }
    if (sampled && t0 + tick * T_s <= t + eps_t) {
      relay_decision(t, y);
      ++tick;
    }
    while (!pending.empty() && pending.front().first <= t + eps_t) {
      apply_valve(t, pending.front().second);
      pending.pop_front();
    }
    if (replay) {
      const ValveSchedule& vs = *sc.valve_replay;
      while (replay_index < vs.t.size() && vs.t[replay_index] <= t + eps_t) {
        command_change(t, vs.command[replay_index] != 0);
        ++replay_index;
      }
    }
    if (t >= t_end - eps_t) {
      if (impact) res.impact_end = ImpactEnd::kTimeLimit;
      done = true;
      break;
    }
    if (need_reset) integ->reset(t, y);
  }

  res.t_end = t;
  if (out_grid && (traj->samples.empty() || traj->samples.back().t < t)) record(t, y);  // the end
  res.stats = integ->stats();
  res.mass_end = y[kMassC] + y[kMassD];
  res.energy_end = model.internal_energy(t, y, sys.mode);
  res.work_gas = y[kWorkGas];
  res.work_friction = y[kWorkFriction];
  res.heat = y[kHeat];

  if (impact) {
    const double v = y[kVelocity];
    if (res.impact_end == ImpactEnd::kAtRest) {
      fig.rebound_speed = 0.0;
    } else if (res.impact_end == ImpactEnd::kBottomedOut) {
      fig.rebound_speed = 0.0;  // undefined: the end stop takes the rest
    } else {
      fig.rebound_speed = std::abs(v);
    }
    if (res.impact_end == ImpactEnd::kTimeLimit)
      fig.stroke_used = std::max(fig.stroke_used, y[kPosition]);
    const double v_end = res.impact_end == ImpactEnd::kBottomedOut ? v : fig.rebound_speed;
    fig.dissipated_energy = 0.5 * M * (v0 * v0 - v_end * v_end);
    fig.absorbed_fraction = kinetic0 > 0 ? fig.dissipated_energy / kinetic0 : 0.0;
    fig.peak_force = ext_Fe.max;
    fig.peak_deceleration = ext_Fdec.max / (M + model.params()[kPPistonMass]);
    fig.peak_pressure = std::max(ext_pC.max, ext_pD.max);
    fig.force_stroke_efficiency = fig.peak_force > 0 && fig.stroke_used > 0
                                      ? kinetic0 / (fig.peak_force * fig.stroke_used)
                                      : 0.0;
    fig.duration = t - t0;
  } else {
    KinematicFigures& k = res.kinematic_figures;
    k.peak_force = ext_Fe.max;
    k.min_force = ext_Fe.min;
    k.peak_pressure_C = ext_pC.max;
    k.peak_pressure_D = ext_pD.max;
    for (size_t i = 1; i < cycle_work.size(); ++i)
      k.energy_per_cycle.push_back(cycle_work[i] - cycle_work[i - 1]);
  }
  if (res.ok()) {
    // Final guard: a figure that is not finite is a numerical failure, never a table entry.
    const double checks[] = {res.energy_end, res.mass_end, ext_pC.max, ext_pD.max, ext_Fe.max};
    for (double c : checks) {
      if (!std::isfinite(c)) {
        res.status = Status::kIntegratorFailure;
        res.message = "non-finite figure";
      }
    }
  }
  return res;
}

}  // namespace paa
