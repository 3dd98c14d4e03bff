#include "core/figure_monitor.h"

#include <algorithm>
#include <cmath>

#include "core/root_locator.h"

namespace paa {

FigureMonitor::FigureMonitor(const Model& model) : model_(model), n_(model.size()) {}

void FigureMonitor::start(double t, const double* y, const Mode& mode, int direction) {
  std::copy(y, y + n_, y_prev_);
  cycle_start_work_ = y[kWorkGas] + y[kWorkFriction];
  add(t, y, mode, direction);
}

void FigureMonitor::add(double t, const double* y, const Mode& mode, int direction) {
  const ForceState f = model_.forces(t, y, mode, direction);
  p_C_.add(f.p_C);
  p_D_.add(f.p_D);
  F_e_.add(f.F_e);
  F_gas_.add(f.F_gas);
  if (model_.is_impact()) F_contact_.add(f.F_gas + f.F_friction);
}

void FigureMonitor::step(const Integrator& integ, const Mode& mode) {
  const double ta = integ.t_previous(), tb = integ.t();
  const double* yb = integ.y();
  const int direction = model_.direction_over(ta, tb, mode);
  add(tb, yb, mode, direction);
  if (tb > ta) {
    double yda[16], ydb[16];
    integ.end_derivatives(yda, ydb);
    double dpCa, dpDa, dpCb, dpDb;
    model_.pressure_rates(ta, y_prev_, yda, mode, &dpCa, &dpDa);
    model_.pressure_rates(tb, yb, ydb, mode, &dpCb, &dpDb);
    const ChamberGeometry& g = model_.geometry();
    const double dFa = g.A1 * dpCa - g.AD * dpDa, dFb = g.A1 * dpCb - g.AD * dpDb;
    double ys[16], yds[16];
    // An interior extremum of a scalar whose rate changes sign between the ends: the rate's
    // zero located on the interpolant to 1e-9 of the step (the value is quadratic there, so
    // it is then exact to ~1e-18 of its variation over the step).
    const double tol = 1e-9 * (tb - ta);
    auto extremum = [&](double ra, double rb, auto&& rate_of) {
      const auto rate = [&](double t) {
        integ.interpolate(t, ys, yds);
        return rate_of(t);
      };
      const double t = locate_zero(rate, ta, tb, ra, rb, tol, 60);
      integ.interpolate(t, ys, nullptr);
      add(t, ys, mode, direction);
    };
    double dpC, dpD;
    auto pressure_rates = [&](double t) { model_.pressure_rates(t, ys, yds, mode, &dpC, &dpD); };
    if (dpCa > 0.0 && dpCb < 0.0)
      extremum(dpCa, dpCb, [&](double t) {
        pressure_rates(t);
        return dpC;
      });
    if (dpDa > 0.0 && dpDb < 0.0)
      extremum(dpDa, dpDb, [&](double t) {
        pressure_rates(t);
        return dpD;
      });
    if ((dFa > 0.0 && dFb < 0.0) || (dFa < 0.0 && dFb > 0.0))
      extremum(dFa, dFb, [&](double t) { return model_.gas_force_rate(t, ys, yds, mode); });
  }
  std::copy(yb, yb + n_, y_prev_);
}

void FigureMonitor::cycle_end(const double* y) {
  const double work = y[kWorkGas] + y[kWorkFriction];
  cycle_work_.push_back(work - cycle_start_work_);
  cycle_start_work_ = work;
}

void FigureMonitor::measure(ImpactMeasurements* m) const {
  m->peak_contact_force = F_contact_.max;
  m->peak_reaction_force = F_e_.max;
  m->peak_gas_force = std::max(F_gas_.max, -F_gas_.min);
  m->peak_pressure = std::max(p_C_.max, p_D_.max);
}

void FigureMonitor::measure(KinematicMeasurements* m) const {
  m->peak_force = F_e_.max;
  m->min_force = F_e_.min;
  m->peak_gas_force = std::max(F_gas_.max, -F_gas_.min);
  m->peak_pressure_C = p_C_.max;
  m->peak_pressure_D = p_D_.max;
  m->energy_per_cycle = cycle_work_;
}

bool FigureMonitor::finite() const {
  return std::isfinite(p_C_.max) && std::isfinite(p_D_.max) && std::isfinite(F_e_.max) &&
         std::isfinite(F_e_.min) && std::isfinite(F_gas_.max);
}

}  // namespace paa
