// line_search_test.cpp: optim/line_search.h golden_section_max: on a unimodal function it
// brackets the maximum with the golden ratio per step (linear convergence, ratio 0.618), it
// stops at the tolerance or the step cap, and minimising by negation gives the same points.
#include "optim/line_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace paa {
namespace {

TEST(LineSearch, GoldenSectionBracketsTheMaximumAtTheGoldenRate) {
  const double peak = 0.3;
  std::vector<double> xs;
  const auto score = [&](double x) {
    xs.push_back(x);
    return -(x - peak) * (x - peak);
  };
  const int steps = 30;
  EXPECT_EQ(golden_section_max(0.0, 1.0, score, steps), steps + 2);
  ASSERT_EQ(xs.size(), static_cast<size_t>(steps + 2));
  // After k steps the bracket is phi^(k+1) wide (the two first points already cut it once):
  // the last point lies within that of the peak.
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  EXPECT_NEAR(xs.back(), peak, std::pow(phi, steps + 1));
  // Linear convergence at the golden rate, not faster: the point 20 evaluations on is within
  // phi^21 of the peak but (a quadratic fit would do better on a parabola) not within 1e-3 of
  // that bound.
  EXPECT_LE(std::abs(xs[21] - peak), std::pow(phi, 20));
  EXPECT_GT(std::abs(xs[21] - peak), 1e-3 * std::pow(phi, 20));
}

TEST(LineSearch, StopsAtTheToleranceAndTheCap) {
  int calls = 0;
  const auto score = [&](double x) {
    ++calls;
    return -std::abs(x - 0.7);
  };
  // Width 1 to below 1e-3: log(1e-3) / log(phi) = 14.4 steps.
  const int n = golden_section_max(0.0, 1.0, score, 100, 1e-3);
  EXPECT_EQ(n, calls);
  EXPECT_GE(n, 2 + 13);
  EXPECT_LE(n, 2 + 16);
  calls = 0;
  EXPECT_EQ(golden_section_max(0.0, 1.0, score, 5, 1e-3), 2 + 5);  // the cap first
}

TEST(LineSearch, MinimisingByNegationVisitsTheSamePoints) {
  std::vector<double> a, b;
  const auto f = [](double x) { return std::sin(5 * x) + x; };  // several local extrema
  golden_section_max(
      0.0, 2.0,
      [&](double x) {
        a.push_back(x);
        return f(x);
      },
      20);
  // A minimisation of -f written as its own loop (the thresholds study's form before the
  // search was shared): keep the left bracket when f1 <= f2 of the minimised function.
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0, hi = 2.0, x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = -f(x1), f2 = -f(x2);
  b = {x1, x2};
  for (int step = 0; step < 20; ++step) {
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = -f(x1);
      b.push_back(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = -f(x2);
      b.push_back(x2);
    }
  }
  EXPECT_EQ(a, b);  // bit for bit
}

}  // namespace
}  // namespace paa
