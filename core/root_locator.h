// root_locator.h: the one scalar root finder of the kernel, the Illinois method (modified
// regula falsi: a secant step inside a bracket, halving the stale end's value when the same
// end moves twice, so that convergence stays superlinear).
//
// Used on an integrator's interpolant by the fast path (event crossings), by both paths
// (grazing crossings, event_search.h) and by the figure monitor (interior extrema: zeros of a
// rate, figure_monitor.h).
//
// Contract: f(lo) = f_lo and f(hi) = f_hi have opposite signs, or f_hi == 0. The bracket is
// narrowed to `tol` (or max_iterations); the result is the end of the final bracket on the
// side of hi, where f has the sign of f_hi (or is zero): for a rising event crossing
// (f_lo < 0 <= f_hi) the first time found at which f >= 0. f is evaluated only strictly
// inside (lo, hi).
#pragma once

namespace paa {

template <class F>
double locate_zero(F&& f, double lo, double hi, double f_lo, double f_hi, double tol,
                   int max_iterations = 100) {
  if (f_hi == 0.0) return hi;
  const bool hi_positive = f_hi > 0.0;
  int side = 0;  // which end moved last: 1 = hi, -1 = lo
  for (int it = 0; it < max_iterations && hi - lo > tol; ++it) {
    double tm = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    if (!(tm > lo && tm < hi)) tm = 0.5 * (lo + hi);  // rounding (or NaN): bisect
    const double fm = f(tm);
    if (fm == 0.0) return tm;
    if ((fm > 0.0) == hi_positive) {
      hi = tm;
      f_hi = fm;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    } else {
      lo = tm;
      f_lo = fm;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    }
  }
  return hi;
}

}  // namespace paa
