// line_search_test.cpp: optim/line_search.h golden_section_max: on a unimodal function it
// brackets the maximum with the golden ratio per step (linear convergence, ratio 0.618), it
// stops at the tolerance or the step cap, and minimising by negation gives the same points.
// scan_golden_max: its grids end exactly at their bounds, its local rounds and golden section
// find a peak narrower than the grid, and nothing is refined when every score is -infinity.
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

TEST(LineSearch, TheScanGridEndsAtItsBounds) {
  for (int n : {2, 3, 7, 126}) {
    EXPECT_EQ(scan_point(20.0, 1500.0, n, 0), 20.0);
    EXPECT_EQ(scan_point(20.0, 1500.0, n, n - 1), 1500.0) << n;
  }
  EXPECT_EQ(scan_point(0.0, 1.0, 5, 2), 0.5);
}

TEST(LineSearch, ScanThenGoldenFindsAPeakNarrowerThanTheGrid) {
  // A peak at 0.4321 of half-width 0.02 on [0, 1]: the 11-point grid (spacing 0.1) sees it at
  // 0.4 only; the golden section on 0.4 +- 1 spacing finds it.
  const double peak = 0.4321;
  std::vector<double> xs;
  const auto score = [&](double x) {
    xs.push_back(x);
    return std::abs(x - peak) < 0.1 ? -std::abs(x - peak) : -1.0;
  };
  ScanGoldenSearch s;
  s.min = 0.0;
  s.max = 1.0;
  s.points = 11;
  s.golden_steps = 40;
  const ScanGoldenResult r = scan_golden_max(s, score);
  EXPECT_EQ(r.scan_x, 0.4);
  EXPECT_EQ(r.scan_score, -std::abs(0.4 - peak));
  EXPECT_NEAR(r.x, peak, 1e-6);
  EXPECT_EQ(r.evaluations, static_cast<int>(xs.size()));
  EXPECT_EQ(r.evaluations, 11 + 40 + 2);
  // Two local rounds of 8 points each before the golden section, on a window grid as well.
  xs.clear();
  s.window_lo = 0.3;
  s.window_hi = 0.5;
  s.local_rounds = 2;
  s.bracket = 2.0;
  const ScanGoldenResult w = scan_golden_max(s, score);
  EXPECT_EQ(w.evaluations, 11 + 11 + 16 + 40 + 2);
  EXPECT_NEAR(w.x, peak, 1e-6);
  // Every point inside the bounds.
  for (double x : xs) EXPECT_TRUE(x >= 0.0 && x <= 1.0) << x;
}

TEST(LineSearch, NothingIsRefinedWhenEveryScoreIsMinusInfinity) {
  int calls = 0;
  ScanGoldenSearch s;
  s.min = 1.0;
  s.max = 2.0;
  s.points = 5;
  s.golden_steps = 10;
  const ScanGoldenResult r = scan_golden_max(s, [&](double) {
    ++calls;
    return -std::numeric_limits<double>::infinity();
  });
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(r.evaluations, 5);
  EXPECT_EQ(r.x, 1.0);  // the smaller x on a tie
  EXPECT_FALSE(std::isfinite(r.scan_score));
}

}  // namespace
}  // namespace paa
