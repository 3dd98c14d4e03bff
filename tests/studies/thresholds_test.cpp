// The threshold search finds the best force_ref of a brute-force fine scan on a tiny grid.
#include "studies/thresholds.h"

#include <gtest/gtest.h>

#include "core/scenario.h"
#include "core/simulate.h"

namespace paa {
namespace {

TEST(Thresholds, FindsTheBruteForceBest) {
  Config base = default_config();  // the paper's device, p_init 0.5 MPa, impact
  ThresholdSearch s;
  s.stroke_limit = 0.095;
  s.hysteresis = {10.0};
  s.force_min = 0;
  s.force_max = 1000;
  s.force_points = 21;  // 50 N apart: the refinement has to do the rest
  s.refine_tolerance = 0.25;
  for (auto [mass, speed] : {std::pair{3.0, 4.0}, std::pair{5.0, 3.0}}) {
    const ThresholdCell cell = find_threshold(base, mass, speed, s);
    ASSERT_TRUE(cell.feasible);
    // Brute force: 1 N apart on the same range.
    double best = 1e300, best_f = -1;
    for (int i = 0; i <= 1000; ++i) {
      Config c = base;
      c.drive.impact.mass = mass;
      c.drive.impact.speed = speed;
      c.controller.force_ref = i;
      c.controller.hysteresis = 10.0;
      const SimulationResult r = simulate(make_scenario(c));
      const ImpactFigures& f = r.impact_figures;
      if (!stopped_the_body(r.outcome) || f.stroke_used.value() > s.stroke_limit) continue;
      if (f.peak_deceleration.value() < best) best = f.peak_deceleration.value(), best_f = i;
    }
    ASSERT_GT(best_f, 0);
    // The search never does worse than its own scan, and lands within 0.5 % of the 1 N
    // brute force (the sawtooth's teeth are narrower than the scan's 50 N, so "within" not
    // "equal"; the refinement may even beat the 1 N grid).
    EXPECT_LE(cell.peak_deceleration, cell.scan_best_deceleration);
    EXPECT_LE(cell.peak_deceleration, best * 1.005) << "brute force best at " << best_f << " N";
    EXPECT_LE(cell.stroke_used, s.stroke_limit);
    // The chosen force is physically sensible: near the ideal M v^2 / (2 stroke_limit).
    const double ideal = 0.5 * mass * speed * speed / s.stroke_limit;
    EXPECT_GT(cell.force_ref, 0.5 * ideal);
    EXPECT_LT(cell.force_ref, 1.5 * ideal);
  }
}

TEST(Thresholds, InfeasibleWhenNothingStopsTheBody) {
  Config base = default_config();
  ThresholdSearch s;
  s.stroke_limit = 0.01;  // 10 mm: the default device cannot stop 10 kg at 5 m/s in that
  s.hysteresis = {10.0};
  s.force_points = 5;
  const ThresholdCell cell = find_threshold(base, 10.0, 5.0, s);
  EXPECT_FALSE(cell.feasible);
  EXPECT_GT(cell.simulations, 0);
}

}  // namespace
}  // namespace paa
