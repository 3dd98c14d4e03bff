// line_search.h: the golden-section refinement of a 1-D search over a sawtooth-like function,
// written once for the two scan-plus-golden-section searches of the suite: the design
// problem's inner force_ref search (optim/design_problem.cpp search_force_ref: a scan of the
// bounds and of a physics window, two local rounds, then this) and the thresholds study's
// per-cell search (studies/thresholds.cpp find_threshold: a dense scan, then this on the
// bracket of the best scan point's neighbours). Their scans stay with them: each has its own
// grid (and the grids' arithmetic is what their committed results were made with).
//
// Contract: golden_section_max(a, c, score, max_steps, tolerance) maximises score on [a, c]
// (a <= c) by golden-section search: it evaluates x1 = c - phi (c - a), x2 = a + phi (c - a),
// then keeps the sub-bracket of the larger score (the left one on a tie) and evaluates one new
// point per step, while the bracket is wider than `tolerance` (a negative tolerance: always)
// and at most `max_steps` steps. score(x) is called for every point in order (the caller keeps
// its own best: the search of a non-unimodal function ends at a local maximum of the bracket,
// and the best point ever evaluated is the answer). Returns the number of evaluations.
// A minimisation passes -f (infinities included: comparisons are unchanged by the negation).
#pragma once

#include <cmath>
#include <functional>

namespace paa {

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

}  // namespace paa
