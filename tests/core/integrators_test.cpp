// integrators_test.cpp: the numerics of both paths (core/fast_integrator.h,
// core/cvode_integrator.h) through simulate(): the observed order of convergence of the fast
// path's Dormand-Prince 5(4) at fixed steps, and the tolerance proportionality of the adaptive
// fast path and of CVODE (the error against a tight reference shrinks with rtol).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/simulate.h"
#include "tests/reference_problems.h"

namespace paa {
namespace {

// A smooth problem without events: the sealed gas spring (valve_area = 0) under the
// reference sine. Its knots are the sine's reversals, every 1/(2f) = 0.2513 s; the fixed
// steps below divide that interval exactly. alpha = 200 W/(m^2 K): with the default alpha = 20
// the motion is nearly conservative and periodic, the leading h^5 term of the global error
// cancels over whole cycles and the observed order is 6 (measured 6.0-6.4, superconvergence);
// strong wall exchange removes that cancellation and shows the method's order 5.
Scenario smooth_problem() {
  Scenario sc = testing::sealed_spring();
  sc.device.heat_transfer_coefficient = 200.0;
  return sc;
}

SimulationOptions fixed(double h) {
  SimulationOptions o;
  o.integrator = IntegratorKind::kFast;
  o.settings.fixed_step = h;
  return o;
}

SimulationOptions adaptive(IntegratorKind kind, double rtol) {
  SimulationOptions o;
  o.integrator = kind;
  o.settings.rtol = rtol;
  return o;
}

TEST(FastIntegrator, ObservedOrderIsFive) {
  const Scenario sc = smooth_problem();
  const double half_period = 0.5 / sc.drive.sine.frequency;  // [s] between knots
  // Reference: CVODE at rtol 1e-13 (it and the fast path at 1e-13 agree to 3e-13 relative
  // here, far below the finest error below, ~1e-10).
  const SimulationResult ref = simulate(sc, adaptive(IntegratorKind::kCvode, 1e-13));
  ASSERT_TRUE(ref.ok()) << ref.message;
  const std::vector<int> per_half = {8, 16, 32};  // steps per half period: h, h/2, h/4
  std::vector<double> e;
  for (int n : per_half) {
    const SimulationResult r = simulate(sc, fixed(half_period / n));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.stats.rejected_steps, 0);
    EXPECT_EQ(r.stats.steps, n * 2 * sc.drive.sine.cycles);
    // The end state's internal energy, a node value (no interpolation).
    e.push_back(std::abs(r.energy_end - ref.energy_end) / ref.energy_end);
  }
  for (size_t i = 0; i + 1 < e.size(); ++i) {
    const double order = std::log2(e[i] / e[i + 1]);
    // DOPRI5 is 5th order (measured 4.8 and 5.0).
    EXPECT_GE(order, 4.5) << "h/" << per_half[i] << " -> h/" << per_half[i + 1] << ": e = " << e[i]
                          << ", " << e[i + 1];
    EXPECT_LE(order, 5.8) << "h/" << per_half[i] << " -> h/" << per_half[i + 1] << ": e = " << e[i]
                          << ", " << e[i + 1];
  }
  EXPECT_GT(e.back(), 1e-11);  // far above the reference's own error
}

// Fixed steps must end exactly at every stop time, however the rounding of t + h accumulates.
// KERNEL BUG (reported): with h = T/256 the sum of 256 rounded steps falls short of the knot
// by more than the clamp's 1e-12 relative slack of the span, the last step leaves a sliver of
// ~1e-15 s and step() fails with "step size 0.000000 s too small" (fast_integrator.cpp,
// step(): `if (h >= span * (1.0 - 1e-12))` and the h_min test after it).
TEST(FastIntegrator, FixedStepsEndExactlyAtStops) {
  const Scenario sc = smooth_problem();
  const double half_period = 0.5 / sc.drive.sine.frequency;
  for (int n : {100, 256, 1000}) {
    const SimulationResult r = simulate(sc, fixed(half_period / n));
    EXPECT_TRUE(r.ok()) << n << " steps per half period: " << r.message;
    EXPECT_EQ(r.stats.steps, n * 2 * sc.drive.sine.cycles) << n;
  }
}

// A fixed step too large for the model (a stage leaves the physical domain) must end in a
// status, not loop. KERNEL BUG (reported): step() retries forever, because on a non-physical
// stage it shrinks h_ but the next attempt takes settings_.fixed_step again. Run in a child
// process with a 5 s alarm so that the hang fails the test instead of stalling the suite.
TEST(FastIntegrator, FixedStepNonPhysicalStageTerminates) {
  Scenario sc = testing::sealed_spring();
  sc.drive.kind = DriveKind::kTriangle;  // h = 0.16 s: 2 steps per stroke
  const double h = 0.5 * 2.0 * sc.drive.triangle.amplitude / sc.drive.triangle.speed;
  std::fflush(nullptr);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(5);
    const SimulationResult r = simulate(sc, fixed(h));
    // Either outcome is a valid answer (ok, or a failure status with a reason).
    _exit(r.ok() || !r.message.empty() ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status)) << "simulate() did not return within 5 s (killed by signal "
                                 << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << ")";
  if (WIFEXITED(status)) {
    EXPECT_EQ(WEXITSTATUS(status), 0);
  }
}

// The triangle's reversal is a discontinuity of zdot: a step that ends at the knot must see
// the ending stroke's velocity in its last stages (c6 = c7 = 1). KERNEL BUG (reported):
// KinematicMotion::evaluate gives a tie at a reversal to the stroke that starts there, so the
// stages at t + h = knot use -v instead of +v: an O(h) error per reversal at fixed steps
// (measured 3.5e-3 relative on the end energy with 16 steps per stroke, halving with h), and
// on the adaptive paths many rejected steps before each reversal (sealed triangle, fast path
// at rtol 3e-10: 159 rejected of 430 attempts, for 3 reversals).
TEST(FastIntegrator, TriangleReversalsKeepTheOrder) {
  Scenario sc = testing::sealed_spring();
  sc.drive.kind = DriveKind::kTriangle;
  sc.device.heat_transfer_coefficient = 200.0;
  const double stroke_time = 2.0 * sc.drive.triangle.amplitude / sc.drive.triangle.speed;
  const SimulationResult ref = simulate(sc, adaptive(IntegratorKind::kCvode, 1e-13));
  ASSERT_TRUE(ref.ok()) << ref.message;
  std::vector<double> e;
  for (int n : {16, 32}) {
    const SimulationResult r = simulate(sc, fixed(stroke_time / n));
    ASSERT_TRUE(r.ok()) << r.message;
    e.push_back(std::abs(r.energy_end - ref.energy_end) / ref.energy_end);
  }
  EXPECT_LT(e[0], 1e-7) << "16 steps per stroke";
  EXPECT_GE(std::log2(e[0] / e[1]), 4.0) << "e = " << e[0] << ", " << e[1];
}

// Tolerance proportionality: the error of an adaptive run falls as rtol falls, against a
// CVODE rtol 1e-13 run (the two paths agree to ~3e-11 at 1e-13), on the sealed spring (no
// events) and on the reference sine (276 valve switches).
void expect_proportional(IntegratorKind kind, const std::vector<double>& rtols) {
  for (const Scenario& sc : {testing::sealed_spring(), testing::reference_sine()}) {
    const SimulationResult ref = simulate(sc, adaptive(IntegratorKind::kCvode, 1e-13));
    ASSERT_TRUE(ref.ok()) << ref.message;
    const bool events = sc.device.valve_area > 0.0;
    std::vector<double> e;
    for (double rtol : rtols) {
      const SimulationResult r = simulate(sc, adaptive(kind, rtol));
      ASSERT_TRUE(r.ok()) << r.message;
      EXPECT_EQ(r.valve_switches, ref.valve_switches);
      e.push_back(std::max({std::abs(r.energy_end - ref.energy_end),
                            std::abs(r.work_gas - ref.work_gas), std::abs(r.heat - ref.heat)}) /
                  ref.energy_end);
    }
    for (size_t i = 0; i + 1 < e.size(); ++i) {
      // Two decades of rtol: at least one decade of error. Measured 13x to 700x.
      EXPECT_LT(e[i + 1], 0.1 * e[i])
          << integrator_name(kind) << (events ? " sine" : " sealed") << " rtol " << rtols[i]
          << " -> " << rtols[i + 1] << ": e = " << e[i] << " -> " << e[i + 1];
    }
    for (size_t i = 0; i < e.size(); ++i) {
      // The global error relative to rtol: O(1..1e2) without events; with 276 switches the
      // fast path reaches ~450 rtol at rtol 1e-10 (its error falls like rtol^0.6 there: each
      // event restarts from the 4th-order dense output), CVODE ~100 rtol.
      EXPECT_LT(e[i], 2e3 * rtols[i])
          << integrator_name(kind) << (events ? " sine" : " sealed") << " rtol " << rtols[i];
    }
  }
}

TEST(FastIntegrator, ErrorShrinksWithTolerance) {
  // From 1e-7: at looser tolerances the sealed spring's steps are set by the drive's knots,
  // not by rtol, and its periodic error partly cancels (measured 7e-6, 1.5e-8, 4e-8 at 1e-5,
  // 1e-6, 1e-7), so proportionality is not expected there.
  expect_proportional(IntegratorKind::kFast, {1e-7, 1e-9, 1e-11});
}

TEST(CvodeIntegrator, ErrorShrinksWithTolerance) {
  expect_proportional(IntegratorKind::kCvode, {1e-6, 1e-8, 1e-10});
}

TEST(Integrators, ReportTheirWork) {
  for (IntegratorKind kind : {IntegratorKind::kFast, IntegratorKind::kCvode}) {
    SimulationOptions o;
    o.integrator = kind;
    o.settings.rtol = 1e-8;
    const SimulationResult r = simulate(testing::reference_triangle(), o);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_GT(r.stats.steps, r.valve_switches) << integrator_name(kind);
    EXPECT_GE(r.stats.rhs_evaluations, r.stats.steps) << integrator_name(kind);
    if (kind == IntegratorKind::kFast) {
      // Six per attempted step (FSAL) plus one per restart, plus the initial-step estimate.
      EXPECT_GE(r.stats.rhs_evaluations, 6 * (r.stats.steps + r.stats.rejected_steps));
      EXPECT_LE(r.stats.rhs_evaluations,
                6 * (r.stats.steps + r.stats.rejected_steps) + r.stats.restarts + 2);
    }
  }
}

}  // namespace
}  // namespace paa
