// event_search.h: the first rising crossing of an OdeSystem's event functions inside one
// integrator step, found on the step's interpolant. Shared by both integration paths.
//
// A crossing of event i is found in one of two ways:
//  - a sign change between the ends, g_i(ta) < 0 <= g_i(tb): located by locate_zero_newton()
//    on g_i and its rate;
//  - a grazing crossing: g_i < 0 at both ends but g_i rises and falls back inside the step
//    (dg_i/dt > 0 at ta and < 0 at tb). Its interior maximum is located as the zero of dg_i/dt
//    on the interpolant; when g_i >= 0 there, the crossing is located between ta and it.
//    An end-point sign test alone misses these when the step is longer than the time the
//    function stays above zero (a relay threshold just below a force peak).
// Assumption (the step-size control resolves the solution on the scale of a step): inside one
// step an event function has at most one interior extremum, so the signs of g and dg/dt at
// the two ends decide whether it can cross zero. A function that starts at g >= 0 (just after
// the event that set it) is not searched in that step.
//
// Contract: `interp(t, y, ydot)` evaluates the step's interpolant at t in [ta, tb] (ydot may
// be null), at least for the components the events read; `y` and `ydot` are caller scratch
// of the system's size whose other components stay finite. Crossing times are located to
// `time_tol` (relative to the step, plus a few ulps of t). Returns the event index of the
// earliest crossing (-1: none) and its time in *t_root (the first time found with g >= 0).
// Each search starts from the zero (or maximum) of the cubic Hermite interpolant of g through
// its values and rates at the ends, so it needs a few evaluations only.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/integrator.h"
#include "core/root_locator.h"

namespace paa {

// The event functions and their rates at both ends of a step (num_events() each).
struct EventEnds {
  const double* g_a;
  const double* g_b;
  const double* rate_a;
  const double* rate_b;
};

enum class CrossingSearch {
  kAll,          // sign changes and grazing crossings (the fast path)
  kGrazingOnly,  // grazing crossings only (CVODE finds the sign changes itself)
};

// The time tolerance of a crossing, relative to the step, for an integration at `rtol`: the
// switch then happens within 0.01 rtol of a step of its true time, so the state error it
// makes (that time times the jump of the derivative, at most the state's change over the
// step) stays two decades below the step's own error; between 1e-13 (rounding of g) and 1e-9.
inline double event_time_tolerance(double rtol) { return std::clamp(0.01 * rtol, 1e-13, 1e-9); }

template <class Interp>
int first_rising_crossing(const OdeSystem& system, Interp&& interp, double ta, double tb,
                          const EventEnds& ends, CrossingSearch search, double time_tol, double* y,
                          double* ydot, double* t_root, long* evaluations) {
  if (!(tb > ta)) return -1;
  const int n_events = system.num_events();
  const double h = tb - ta;
  double g[8], rate[8];
  const double crossing_tol = time_tol * h + 4e-16 * std::max(1.0, std::abs(tb));
  // The maximum's time to 1e-9 of the step: g there is then within ~1e-18 g''h^2 of the
  // interpolant's maximum (quadratic near it), far below any threshold margin.
  const double max_tol = 1e-9 * h;
  int found = -1;
  double t_found = tb;
  for (int i = 0; i < n_events; ++i) {
    if (!(ends.g_a[i] < 0.0)) continue;
    double hi = tb, g_hi = ends.g_b[i], rate_hi = ends.rate_b[i];
    if (!(g_hi >= 0.0)) {
      if (!(ends.rate_a[i] > 0.0 && ends.rate_b[i] < 0.0)) continue;  // no interior maximum
      const auto rate_of = [&](double t) {
        interp(t, y, ydot);
        system.event_rates(t, y, ydot, rate);
        ++*evaluations;
        return rate[i];
      };
      const double guess = ta + h * hermite_maximum(ends.g_a[i], ends.g_b[i], h * ends.rate_a[i],
                                                    h * ends.rate_b[i]);
      const double t_max =
          locate_zero(rate_of, ta, tb, ends.rate_a[i], ends.rate_b[i], max_tol, 100, guess);
      interp(t_max, y, nullptr);
      system.events(t_max, y, g);
      ++*evaluations;
      if (!(g[i] >= 0.0)) continue;  // the maximum stays below zero
      hi = t_max;
      g_hi = g[i];
      rate_hi = 0.0;
    } else if (search == CrossingSearch::kGrazingOnly) {
      continue;
    }
    // Each point with its rate: Newton steps (two or three points a crossing).
    const auto value_rate_of = [&](double t, double* slope) {
      interp(t, y, ydot);
      system.events_and_rates(t, y, ydot, g, rate);
      ++*evaluations;
      *slope = rate[i];
      return g[i];
    };
    const double span = hi - ta;
    const double x = hermite_zero(ends.g_a[i], g_hi, span * ends.rate_a[i], span * rate_hi);
    const double t = locate_zero_newton(value_rate_of, ta, hi, ends.g_a[i], g_hi, crossing_tol, 100,
                                        ta + span * x);
    if (found < 0 || t < t_found) {
      found = i;
      t_found = t;
    }
  }
  if (found >= 0) *t_root = t_found;
  return found;
}

}  // namespace paa
