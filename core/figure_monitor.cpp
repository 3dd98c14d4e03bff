#include "core/figure_monitor.h"

#include <algorithm>
#include <cmath>

#include "core/root_locator.h"

namespace paa {

FigureMonitor::FigureMonitor(const Model& model) : model_(model), n_(model.size()) {}

void FigureMonitor::start(double t, const double* y, const Mode& mode, int direction) {
  std::copy(y, y + n_, y_prev_);
  cycle_start_work_ = y[kWorkGas] + y[kWorkFriction];
  const ForceState f = add(t, y, mode, direction, nullptr, nullptr, &end_.T);
  end_.p_C = f.p_C;
  end_.p_D = f.p_D;
  end_.F_gas = f.F_gas;
  end_t_ = t;
  end_valid_ = false;  // no rates yet
}

ForceState FigureMonitor::add(double t, const double* y, const Mode& mode, int direction,
                              const double* ydot, ForceRates* rates,
                              TemperatureState* temperatures) {
  TemperatureState T;
  const ForceState f = model_.forces(t, y, ydot, mode, direction, rates, &T);
  p_C_.add(f.p_C);
  p_D_.add(f.p_D);
  if (temperatures) *temperatures = T;
  T_C_.add(T.T_C);
  T_D_.add(T.T_D);
  F_gas_.add(f.F_gas);
  // The impact's F_e is the contact force times M / (M + m) (Model::reaction_force): its peak
  // follows from the contact force's (measure()).
  if (model_.is_impact())
    F_contact_.add(f.F_gas + f.F_friction);
  else
    F_e_.add(model_.reaction_force(f));
  return f;
}

void FigureMonitor::rates(double t, const double* y, const double* ydot, const Mode& mode,
                          Point* p) const {
  ForceRates r;
  const ForceState f = model_.forces(t, y, ydot, mode, 0, &r, &p->T);
  p->p_C = f.p_C;
  p->p_D = f.p_D;
  p->F_gas = f.F_gas;
  p->dp_C = r.dp_C;
  p->dp_D = r.dp_D;
  p->dF_gas = r.dF_gas;
}

void FigureMonitor::step(const Integrator& integ, const Mode& mode) {
  const double ta = integ.t_previous(), tb = integ.t();
  const double* yb = integ.y();
  const int direction = model_.direction_over(ta, tb, mode);
  double yda[16], ydb[16];
  integ.end_derivatives(yda, ydb);
  ForceRates rb;
  Point a = end_, b;
  const ForceState fb = add(tb, yb, mode, direction, ydb, &rb, &b.T);
  b.p_C = fb.p_C;
  b.p_D = fb.p_D;
  b.F_gas = fb.F_gas;
  b.dp_C = rb.dp_C;
  b.dp_D = rb.dp_D;
  b.dF_gas = rb.dF_gas;
  if (tb > ta) {
    const bool same_start = end_valid_ && ta == end_t_ &&
                            std::equal(yda, yda + n_, end_ydot_);  // no restart in between
    if (!same_start) rates(ta, y_prev_, yda, mode, &a);
    const double h = tb - ta;
    double ys[16], yds[16];
    // An interior extremum of a scalar whose rate changes sign between the ends: the rate's
    // zero, from the maximum of the scalar's cubic Hermite interpolant, located on the
    // integrator's interpolant to 1e-6 of the step (the value is quadratic there, so it is
    // then exact to ~1e-12 of its variation over the step).
    const double tol = 1e-6 * h;
    auto extremum = [&](double va, double vb, double ra, double rb, auto&& rate_of) {
      // The cubic through the values with the rates; a minimum is the maximum of -v.
      const double sign = ra > 0.0 ? 1.0 : -1.0;
      const double x = hermite_maximum(sign * va, sign * vb, sign * h * ra, sign * h * rb);
      const auto rate = [&](double t) {
        integ.interpolate(t, ys, yds);
        return rate_of(t);
      };
      const double t = locate_zero(rate, ta, tb, ra, rb, tol, 60, ta + h * x);
      integ.interpolate(t, ys, nullptr);
      add(t, ys, mode, direction);
    };
    Point m;
    if (a.dp_C > 0.0 && b.dp_C < 0.0)
      extremum(a.p_C, b.p_C, a.dp_C, b.dp_C, [&](double t) {
        rates(t, ys, yds, mode, &m);
        return m.dp_C;
      });
    if (a.dp_D > 0.0 && b.dp_D < 0.0)
      extremum(a.p_D, b.p_D, a.dp_D, b.dp_D, [&](double t) {
        rates(t, ys, yds, mode, &m);
        return m.dp_D;
      });
    if (a.T.dT_C > 0.0 && b.T.dT_C < 0.0)
      extremum(a.T.T_C, b.T.T_C, a.T.dT_C, b.T.dT_C, [&](double t) {
        rates(t, ys, yds, mode, &m);
        return m.T.dT_C;
      });
    if (a.T.dT_D > 0.0 && b.T.dT_D < 0.0)
      extremum(a.T.T_D, b.T.T_D, a.T.dT_D, b.T.dT_D, [&](double t) {
        rates(t, ys, yds, mode, &m);
        return m.T.dT_D;
      });
    if ((a.dF_gas > 0.0 && b.dF_gas < 0.0) || (a.dF_gas < 0.0 && b.dF_gas > 0.0))
      extremum(a.F_gas, b.F_gas, a.dF_gas, b.dF_gas, [&](double t) {
        rates(t, ys, yds, mode, &m);
        return m.dF_gas;
      });
    std::copy(ydb, ydb + n_, end_ydot_);
    end_valid_ = true;
  } else {
    end_valid_ = false;
  }
  end_ = b;
  end_t_ = tb;
  std::copy(yb, yb + n_, y_prev_);
}

void FigureMonitor::cycle_end(const double* y) {
  const double work = y[kWorkGas] + y[kWorkFriction];
  cycle_work_.push_back(work - cycle_start_work_);
  cycle_start_work_ = work;
}

void FigureMonitor::measure(ImpactMeasurements* m) const {
  m->peak_contact_force = F_contact_.max;
  m->peak_reaction_force = F_contact_.max * m->body_mass / m->moving_mass;
  m->peak_gas_force = std::max(F_gas_.max, -F_gas_.min);
  m->peak_pressure = std::max(p_C_.max, p_D_.max);
  m->peak_temperature_C = T_C_.max;
  m->peak_temperature_D = T_D_.max;
}

void FigureMonitor::measure(KinematicMeasurements* m) const {
  m->peak_force = F_e_.max;
  m->min_force = F_e_.min;
  m->peak_gas_force = std::max(F_gas_.max, -F_gas_.min);
  m->peak_pressure_C = p_C_.max;
  m->peak_pressure_D = p_D_.max;
  m->peak_temperature_C = T_C_.max;
  m->peak_temperature_D = T_D_.max;
  m->energy_per_cycle = cycle_work_;
}

bool FigureMonitor::finite() const {
  const Extremum& F = model_.is_impact() ? F_contact_ : F_e_;
  return std::isfinite(p_C_.max) && std::isfinite(p_D_.max) && std::isfinite(T_C_.max) &&
         std::isfinite(T_D_.max) && std::isfinite(F.max) && std::isfinite(F.min) &&
         std::isfinite(F_gas_.max) && std::isfinite(F_gas_.min);
}

}  // namespace paa
