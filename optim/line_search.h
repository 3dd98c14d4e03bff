// line_search.h: the one scan-plus-golden-section 1-D search of the suite, over a sawtooth-like
// function: the design problem's inner force_ref search (optim/design_problem.cpp
// search_force_ref: a scan of the bounds and of a physics window, two local rounds, then the
// golden section) and the thresholds study's per-cell search (studies/thresholds.cpp
// find_threshold: a dense scan, then the golden section on the best scan point's neighbours).
//
// Contract:
// - scan_point(lo, hi, n, k) is the one grid arithmetic: point k of n (n >= 2) evenly spaced
//   from lo to hi, lo + (hi - lo) k / (n - 1) (k = 0 gives lo, k = n - 1 gives hi exactly).
// - golden_section_max(a, c, score, max_steps, tolerance) maximises score on [a, c] (a <= c) by
//   golden-section search: it evaluates x1 = c - phi (c - a), x2 = a + phi (c - a), then keeps
//   the sub-bracket of the larger score (the left one on a tie) and evaluates one new point per
//   step, while the bracket is wider than `tolerance` (a negative tolerance: always) and at most
//   `max_steps` steps. Returns the number of evaluations.
// - scan_golden_max(search, score) maximises score on [search.min, search.max]: the grid of
//   `points` over the bounds, and over [window_lo, window_hi] when that is not empty (spacing:
//   the finer grid's); `local_rounds` rounds of 8 points in +- spacing around the best so far
//   (those inside the bounds; spacing / 4 after each); then the golden section on the best so
//   far +- `bracket` spacings (clamped to the bounds), unless every score so far is -infinity
//   (nothing to refine). The best is the largest score, the smaller x on a tie; the scan's best
//   (grid points only, before the local rounds) is returned too.
// - score(x) is called for every point in order (a caller may keep its own best: the search of
//   a non-unimodal function ends at a local maximum of the bracket, and the best point ever
//   evaluated is the answer). A minimisation passes -f (infinities included: comparisons are
//   unchanged by the negation).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "core/check.h"

namespace paa {

inline double scan_point(double lo, double hi, int n, int k) {
  return lo + (hi - lo) * k / (n - 1);
}

inline int golden_section_max(double a, double c, const std::function<double(double)>& score,
                              int max_steps, double tolerance = -1.0) {
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = c - phi * (c - a), x2 = a + phi * (c - a);
  double s1 = score(x1), s2 = score(x2);
  int evaluations = 2;
  for (int step = 0; c - a > tolerance && step < max_steps; ++step, ++evaluations) {
    if (s1 >= s2) {
      c = x2;
      x2 = x1;
      s2 = s1;
      x1 = c - phi * (c - a);
      s1 = score(x1);
    } else {
      a = x1;
      x1 = x2;
      s1 = s2;
      x2 = a + phi * (c - a);
      s2 = score(x2);
    }
  }
  return evaluations;
}

struct ScanGoldenSearch {
  double min = 0.0, max = 0.0;              // the bounds every point keeps (min <= max)
  double window_lo = 0.0, window_hi = 0.0;  // a second grid when window_hi > window_lo
  int points = 3;                           // per grid, >= 2
  int local_rounds = 0;                     // rounds of 8 points around the best
  double bracket = 1.0;                     // the golden section's half-width [spacings]
  int golden_steps = 0;                     // golden_section_max's max_steps and tolerance
  double tolerance = -1.0;
};

struct ScanGoldenResult {
  double x = 0.0, score = -std::numeric_limits<double>::infinity();            // the best point
  double scan_x = 0.0, scan_score = -std::numeric_limits<double>::infinity();  // grids only
  int evaluations = 0;
};

inline ScanGoldenResult scan_golden_max(const ScanGoldenSearch& s,
                                        const std::function<double(double)>& score) {
  PAA_CHECK(s.points >= 2 && s.min <= s.max, "scan_golden_max: points >= 2 on [min, max]");
  ScanGoldenResult r;
  r.x = r.scan_x = s.min;
  const auto run = [&](double x) {
    const double v = score(x);
    ++r.evaluations;
    if (v > r.score || (v == r.score && x < r.x)) {
      r.score = v;
      r.x = x;
    }
    return v;
  };
  const int n = s.points;
  double spacing = (s.max - s.min) / (n - 1);
  for (int k = 0; k < n; ++k) run(scan_point(s.min, s.max, n, k));
  if (s.window_hi > s.window_lo) {
    for (int k = 0; k < n; ++k) run(scan_point(s.window_lo, s.window_hi, n, k));
    spacing = std::min(spacing, (s.window_hi - s.window_lo) / (n - 1));
  }
  r.scan_x = r.x;
  r.scan_score = r.score;
  for (int round = 0; round < s.local_rounds; ++round) {
    const double centre = r.x;
    for (int k = 0; k < 8; ++k) {
      const double x = centre - spacing + 2.0 * spacing * (k + 0.5) / 8.0;
      if (x >= s.min && x <= s.max) run(x);
    }
    spacing /= 4.0;
  }
  if (r.score == -std::numeric_limits<double>::infinity()) return r;
  golden_section_max(std::max(s.min, r.x - s.bracket * spacing),
                     std::min(s.max, r.x + s.bracket * spacing), run, s.golden_steps, s.tolerance);
  return r;
}

}  // namespace paa
