// root_locator.h: the scalar root finder of the kernel, the Illinois method (modified regula
// falsi: a secant step inside a bracket, halving the stale end's value when the same end moves
// twice, so that convergence stays superlinear), in two forms: locate_zero() from values only,
// locate_zero_newton() when each point's slope comes with its value (Newton steps kept inside
// the same bracket, the Illinois point where a Newton point is not usable).
//
// Used on an integrator's interpolant: locate_zero_newton() for event crossings (both paths,
// event_search.h: the events with their rates), locate_zero() for the maximum of a grazing
// event function (event_search.h) and by the figure monitor (interior extrema: zeros of a rate,
// figure_monitor.h).
//
// Contract: f(lo) = f_lo and f(hi) = f_hi have opposite signs, or f_hi == 0. The bracket is
// narrowed to `tol` (or max_iterations); the result is the end of the final bracket on the
// side of hi, where f has the sign of f_hi (or is zero): for a rising event crossing
// (f_lo < 0 <= f_hi) the first time found at which f >= 0. f is evaluated only strictly
// inside (lo, hi). `guess` (when inside the bracket) is the first point tried instead of the
// secant point, and `guess_slope` f' near the zero: the search then brackets the zero
// tightly at once and ends as soon as a point on the hi side is predicted within tol of it.
// A good guess (hermite_zero() and its slope) finds a crossing in three or four evaluations.
#pragma once

#include <cmath>
#include <limits>

namespace paa {

// The zero in (0, 1) of the cubic Hermite interpolant of a function with values f0, f1 and
// derivatives d0, d1 (per unit of the interval) at 0 and 1, by Newton steps on the cubic from
// the secant point; NaN when none is found inside. *slope (optional): the cubic's derivative
// there, per unit of the interval.
inline double hermite_zero(double f0, double f1, double d0, double d1, double* slope = nullptr) {
  double x = f0 / (f0 - f1), dp = 0.0;
  for (int it = 0; it < 4; ++it) {
    const double x2 = x * x, x3 = x2 * x;
    const double p = (2 * x3 - 3 * x2 + 1) * f0 + (x3 - 2 * x2 + x) * d0 + (3 * x2 - 2 * x3) * f1 +
                     (x3 - x2) * d1;
    dp = (6 * x2 - 6 * x) * (f0 - f1) + (3 * x2 - 4 * x + 1) * d0 + (3 * x2 - 2 * x) * d1;
    if (!(dp != 0.0)) break;
    x -= p / dp;
  }
  if (slope) *slope = dp;
  return x > 0.0 && x < 1.0 ? x : std::numeric_limits<double>::quiet_NaN();
}

// The maximum in (0, 1) of the same cubic when d0 > 0 > d1: the zero of its derivative (a
// quadratic) between 0 and 1; NaN when none is found inside.
inline double hermite_maximum(double f0, double f1, double d0, double d1) {
  const double a = 6 * (f0 - f1) + 3 * (d0 + d1), b = -6 * (f0 - f1) - 4 * d0 - 2 * d1, c = d0;
  double x;
  if (std::abs(a) < 1e-12 * (std::abs(b) + std::abs(c))) {
    x = -c / b;
  } else {
    const double disc = b * b - 4 * a * c;
    if (!(disc >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
    // The root where the derivative falls through zero (p'' < 0), written without cancellation.
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    const double r1 = q / a, r2 = c / q;
    x = (r1 > 0.0 && r1 < 1.0) ? r1 : r2;
  }
  return x > 0.0 && x < 1.0 ? x : std::numeric_limits<double>::quiet_NaN();
}

// The same bracket contract, with f' known at each point: fd(t, &slope) returns f(t) and sets
// slope to f'(t). Newton steps from `guess` (when inside the bracket), each kept inside the
// bracket (else the Illinois point); ends as soon as a point on the hi side is predicted
// within tol of the zero, and a point on the lo side predicted within tol / 2 of it is followed
// by the point tol / 2 past the zero. From a good guess (hermite_zero()) a crossing takes two
// or three evaluations (locate_zero() without the slopes: four or five).
template <class FD>
double locate_zero_newton(FD&& fd, double lo, double hi, double f_lo, double f_hi, double tol,
                          int max_iterations = 100,
                          double guess = std::numeric_limits<double>::quiet_NaN()) {
  if (f_hi == 0.0) return hi;
  const bool hi_positive = f_hi > 0.0;
  const double towards_hi = 1.0;  // Assumption (the callers'): lo < hi
  int side = 0;                   // which end moved last: 1 = hi, -1 = lo
  double next = guess;
  for (int it = 0; it < max_iterations && hi - lo > tol; ++it) {
    double tm = next;
    if (!(tm > lo && tm < hi)) tm = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    if (!(tm > lo && tm < hi)) tm = 0.5 * (lo + hi);  // rounding (or NaN): bisect
    double slope = std::numeric_limits<double>::quiet_NaN();
    const double fm = fd(tm, &slope);
    if (fm == 0.0) return tm;
    const bool on_hi = (fm > 0.0) == hi_positive;
    if (on_hi) {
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
    const double distance = -fm / slope;  // NaN without a usable slope: the Illinois point
    if (on_hi && std::abs(distance) <= tol) return hi;
    next = tm + distance;
    if (!on_hi && std::abs(distance) <= 0.5 * tol) next += 0.5 * tol * towards_hi;
  }
  return hi;
}

template <class F>
double locate_zero(F&& f, double lo, double hi, double f_lo, double f_hi, double tol,
                   int max_iterations = 100,
                   double guess = std::numeric_limits<double>::quiet_NaN(),
                   double guess_slope = std::numeric_limits<double>::quiet_NaN()) {
  if (f_hi == 0.0) return hi;
  const bool hi_positive = f_hi > 0.0;
  const bool have_slope = std::isfinite(guess_slope) && guess_slope != 0.0;
  double value_lo = f_lo, value_hi = f_hi;  // f at the ends (f_lo, f_hi get halved)
  int side = 0;                             // which end moved last: 1 = hi, -1 = lo
  double next = guess;                      // a point to try instead of the secant one
  for (int it = 0; it < max_iterations && hi - lo > tol; ++it) {
    double tm = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    const bool guessed = it == 0 && next > lo && next < hi;
    if (next > lo && next < hi) tm = next;
    next = std::numeric_limits<double>::quiet_NaN();
    if (!(tm > lo && tm < hi)) tm = 0.5 * (lo + hi);  // rounding (or NaN): bisect
    const double fm = f(tm);
    if (fm == 0.0) return tm;
    const bool on_hi = (fm > 0.0) == hi_positive;
    if (on_hi) {
      hi = tm;
      f_hi = value_hi = fm;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    } else {
      lo = tm;
      f_lo = value_lo = fm;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    }
    // The distance from tm to the zero, predicted with the guess's slope (f' near the zero)
    // or, without one, the chord through the bracket. A point on the hi side within tol of
    // the zero ends the search; one on the lo side within tol / 2 is followed by the step
    // twice that far, onto the hi side within tol. After the guess: a Newton step overshot by
    // half, which brackets the zero tightly from the other side for the secant steps.
    const double slope = have_slope ? guess_slope : (value_hi - value_lo) / (hi - lo);
    const double distance = -fm / slope;
    if (on_hi && std::abs(distance) <= tol) return hi;
    if (guessed && have_slope) {
      next = tm + 1.5 * distance;
    } else if (!on_hi && std::abs(distance) <= 0.5 * tol) {
      next = tm + 2.0 * distance;
    }
  }
  return hi;
}

}  // namespace paa
