// root_locator_test.cpp: the bracketing zero finders of core/root_locator.h on functions with
// known zeros: the result is on the hi side of the zero within the tolerance, from a good guess
// in a few evaluations, and without a usable slope (or guess) still inside the bracket.
#include "core/root_locator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace paa {
namespace {

// A rising crossing: f(t) = exp(t) - 2 on [0, 1], zero at ln 2.
TEST(LocateZeroNewton, EndsOnTheHiSideWithinTolInAFewEvaluations) {
  const double zero = std::log(2.0), tol = 1e-9;
  int evaluations = 0;
  const auto fd = [&](double t, double* slope) {
    ++evaluations;
    *slope = std::exp(t);
    return std::exp(t) - 2.0;
  };
  // The guess of event_search.h: the zero of the cubic Hermite interpolant through the ends.
  const double f0 = -1.0, f1 = std::exp(1.0) - 2.0;
  const double guess = hermite_zero(f0, f1, 1.0, std::exp(1.0));
  ASSERT_TRUE(guess > 0.0 && guess < 1.0);
  const double t = locate_zero_newton(fd, 0.0, 1.0, f0, f1, tol, 100, guess);
  EXPECT_GE(t, zero);  // the first time found at which f >= 0
  EXPECT_LE(t - zero, tol);
  EXPECT_LE(evaluations, 3);
}

// A falling function (hi side negative) and no slope at all: the Illinois points still
// narrow the bracket to tol.
TEST(LocateZeroNewton, WithoutASlopeFallsBackToTheBracket) {
  const double zero = 0.3, tol = 1e-10;
  int evaluations = 0;
  const auto fd = [&](double t, double* slope) {
    ++evaluations;
    *slope = std::numeric_limits<double>::quiet_NaN();
    return std::cos(t) - std::cos(zero);  // > 0 below 0.3, < 0 above on [0, 1]
  };
  const double t =
      locate_zero_newton(fd, 0.0, 1.0, 1.0 - std::cos(zero), std::cos(1.0) - std::cos(zero), tol);
  EXPECT_GE(t, zero);
  EXPECT_LE(t - zero, tol);
  EXPECT_LT(evaluations, 100);
}

// No more evaluations than locate_zero() with the cubic's slope, on the same crossing and
// guess; the interval spans 1.2 rad of phase (a coarse guess, not a resolved step's).
TEST(LocateZeroNewton, NeedsNoMoreEvaluationsThanTheIllinoisSearch) {
  const double tol = 1e-9;
  // f(t) = sin(3 t) - 0.5 rises through zero at asin(0.5) / 3 on [0, 0.4].
  const double lo = 0.0, hi = 0.4, f_lo = -0.5, f_hi = std::sin(1.2) - 0.5;
  const double h = hi - lo;
  double slope = 0.0;
  const double x = hermite_zero(f_lo, f_hi, h * 3.0, h * 3.0 * std::cos(1.2), &slope);
  int newton = 0, illinois = 0;
  locate_zero_newton(
      [&](double t, double* s) {
        ++newton;
        *s = 3.0 * std::cos(3.0 * t);
        return std::sin(3.0 * t) - 0.5;
      },
      lo, hi, f_lo, f_hi, tol, 100, lo + h * x);
  locate_zero(
      [&](double t) {
        ++illinois;
        return std::sin(3.0 * t) - 0.5;
      },
      lo, hi, f_lo, f_hi, tol, 100, lo + h * x, slope / h);
  EXPECT_LE(newton, illinois);
}

}  // namespace
}  // namespace paa
