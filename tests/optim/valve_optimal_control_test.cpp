// Tests of optim/valve_optimal_control.h: the sparse Jacobian of the collocation against
// central differences of the whole constraint vector, and the bound between the ideal
// rectangular force and the relay.
#include "optim/valve_optimal_control.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "optim/design_problem.h"

namespace paa {
namespace {

constexpr double kStrokeLimit = 0.09;  // [m]

// A relay design that stops 3 kg at 5 m/s within 0.09 m below 15 g (found by `paa optimize`
// on the default problem, rounded).
Scenario relay_impact() {
  DesignProblem p = default_design_problem();
  // The ideal relay this adaptive design of the issue-3 problem was found with.
  p.base.controller.sample_period = p.base.controller.delay = 0.0;
  const DesignPoint x = {8.85e-5, 3.4e-6, 0.99e6, 21.5e-6, 406.0, 18.4};
  return design_scenario(p, x, 5.0);
}

TEST(ValveCollocation, JacobianMatchesFiniteDifferences) {
  ValveBoundSettings s;
  s.intervals = 20;
  s.stroke_limit = kStrokeLimit;
  const ValveCollocation c(relay_impact(), s);
  const int n = c.num_variables(), m = c.num_constraints();
  std::vector<double> x(n);
  std::string why;
  ASSERT_TRUE(c.initial_guess(x.data(), &why)) << why;
  // Interior valve openings (the guess has u in {0, 1}, where u is clamped).
  for (int k = 0; k <= c.intervals(); ++k) x[7 * k + 6] = 0.2 + 0.6 * ((k * 37) % 11) / 10.0;

  std::vector<int> rows, cols;
  c.jacobian_structure(&rows, &cols);
  std::vector<double> values(rows.size());
  ASSERT_TRUE(c.jacobian_values(x.data(), values.data()));
  std::set<std::pair<int, int>> pattern;
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_TRUE(pattern.insert({rows[i], cols[i]}).second) << "duplicate entry";
  }
  // Dense central differences of the whole constraint vector, another step size.
  std::vector<double> dense(static_cast<size_t>(n) * m), gp(m), gm(m);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    ASSERT_TRUE(c.constraints(xp.data(), gp.data()));
    ASSERT_TRUE(c.constraints(xm.data(), gm.data()));
    for (int r = 0; r < m; ++r) dense[static_cast<size_t>(r) * n + j] = (gp[r] - gm[r]) / (2 * h);
  }
  double worst = 0.0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const double d = dense[static_cast<size_t>(rows[i]) * n + cols[i]];
    worst = std::max(worst, std::abs(values[i] - d) / std::max(1.0, std::abs(d)));
  }
  EXPECT_LT(worst, 1e-5);  // two difference steps (1e-7, 1e-6) on a smooth right-hand side
  // Outside the pattern the constraints do not depend on the variable at all.
  for (int r = 0; r < m; ++r) {
    for (int j = 0; j < n; ++j) {
      if (pattern.count({r, j})) continue;
      ASSERT_EQ(dense[static_cast<size_t>(r) * n + j], 0.0) << "row " << r << " col " << j;
    }
  }
  // The objective is a_max / a_ref: gradient one-hot.
  std::vector<double> grad(n);
  c.objective_gradient(x.data(), grad.data());
  EXPECT_EQ(grad[n - 1], 1.0);
  EXPECT_EQ(std::count(grad.begin(), grad.end(), 0.0), n - 1);
}

TEST(ValveBound, LiesBetweenTheIdealForceAndTheRelay) {
  const Scenario sc = relay_impact();
  SimulationOptions opt;
  const SimulationResult relay = simulate(sc, opt);
  ASSERT_TRUE(relay.ok());
  // The relay's own stroke as the limit: the relay is then one admissible u(t).
  const double stroke_limit = relay.impact_figures.stroke_used.value();
  ASSERT_NEAR(stroke_limit, kStrokeLimit, 1e-3);
  ValveBoundSettings s;
  s.intervals = 40;
  s.stroke_limit = stroke_limit;
  const ValveBoundResult b = valve_control_bound(sc, s);
  ASSERT_TRUE(b.solved) << b.status;
  const double ideal = 5.0 * 5.0 / (2 * stroke_limit);
  // Trapezoidal collocation error on 40 intervals: allow 0.5 % below the ideal force.
  EXPECT_GE(b.peak_deceleration, 0.995 * ideal);
  EXPECT_LE(b.peak_deceleration, relay.impact_figures.peak_deceleration.value());
  EXPECT_LE(b.final_stroke, stroke_limit * (1 + 1e-6));
  EXPECT_NEAR(b.v.back(), 0.0, 1e-9);
  EXPECT_EQ(b.t.size(), 41u);
  for (double u : b.u) {
    EXPECT_GE(u, -1e-8);
    EXPECT_LE(u, 1 + 1e-8);
  }
  for (double a : b.deceleration) EXPECT_LE(a, b.peak_deceleration * (1 + 1e-6));
}

}  // namespace
}  // namespace paa
