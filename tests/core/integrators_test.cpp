// integrators_test.cpp: the numerics of both paths (core/fast_integrator.h,
// core/cvode_integrator.h). Through simulate(): the observed order of convergence of the fast
// path's Dormand-Prince 5(4) at fixed steps, and the tolerance proportionality of the adaptive
// fast path and of CVODE (the error against a tight reference shrinks with rtol). And a
// generic suite run on both paths through the Integrator interface on problems with exact
// solutions (tests/reference_problems.h): global and dense-output error against rtol, the
// event time, a grazing event, a restart, the fast path's order, and the work budget.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/cvode_integrator.h"
#include "core/fast_integrator.h"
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
// Regression test of a fixed kernel bug: with h = T/256 the sum of 256 rounded steps fell short
// of the knot, the last step left a sliver of ~1e-15 s and step() failed with "step size too
// small"; fast_integrator.cpp step() now ends a fixed step at the stop it reaches.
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
// status, not loop. Regression test of a fixed kernel bug (step() retried forever: on a
// non-physical stage it shrank h_ but the next attempt took the fixed step again). Run in a
// child process with a 5 s alarm so that a hang fails the test instead of stalling the suite.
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
// the ending stroke's velocity in its last stages (c6 = c7 = 1). Regression test of a fixed
// kernel bug: KinematicMotion::evaluate gave a tie at a reversal to the stroke that starts
// there, so the stages at t + h = knot used -v instead of +v (now the step's drive segment,
// Mode::drive_segment, decides): an O(h) error per reversal at fixed steps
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

// --- The generic suite: both integrators on problems with exact solutions --------------------
// (tests/reference_problems.h: linear decay with a known event time, a harmonic oscillator
// with a grazing event), driven directly through the Integrator interface.

namespace generic {

using testing::ExactProblem;
using testing::HarmonicOscillator;
using testing::LinearDecay;

// kErrorConstant: the global error bound in units of rtol on these problems.
struct FastPath {
  static constexpr double kErrorConstant = 100.0;  // measured up to 15
  static std::unique_ptr<Integrator> make(const OdeSystem& s, const IntegratorSettings& o) {
    return std::make_unique<FastIntegrator>(s, o);
  }
};
struct CvodePath {
  // BDF on an oscillator: the phase error grows over the two periods (measured up to 1500).
  static constexpr double kErrorConstant = 3000.0;
  static std::unique_ptr<Integrator> make(const OdeSystem& s, const IntegratorSettings& o) {
    return std::make_unique<CvodeIntegrator>(s, o);
  }
};

struct PathNames {
  template <class T>
  static std::string GetName(int) {
    return std::is_same_v<T, FastPath> ? "fast" : "cvode";
  }
};

// What one run over [0, t_end] gave.
struct RunResult {
  std::vector<double> event_times;  // every root, in order (the run restarts after each)
  double error_end = 0.0;           // max |y - exact| at t_end
  double dense_error = 0.0;         // max |y - exact| at 3 interior points of every step
  double event_state_error = 0.0;   // max |y - exact| at the roots
  IntegratorStats stats;
  std::string failure;  // empty: the run reached t_end
  FailureKind failure_kind = FailureKind::kNone;
  double step_before_restart = 0.0, step_after_restart = 0.0;  // [s] last_step() around it
};

double max_error(const ExactProblem& p, double t, const double* y) {
  double ye[16], e = 0.0;
  p.exact(t, ye);
  for (int i = 0; i < p.size(); ++i) e = std::max(e, std::abs(y[i] - ye[i]));
  return e;
}

// Integrates p from its exact initial state, restarting (reset) after every event and, when
// t_restart is inside the run, there.
RunResult run(Integrator& integ, const ExactProblem& p, double t_restart = -1.0) {
  RunResult out;
  double y[16];
  p.exact(0.0, y);
  integ.reset(0.0, y);
  const double t_end = p.t_end();
  double t = 0.0;
  bool restart_pending = t_restart > 0.0 && t_restart < t_end;
  bool measure_after = false;
  for (int guard = 0; t < t_end && guard < 10'000'000; ++guard) {
    const double stop = restart_pending ? t_restart : t_end;
    const StepResult r = integ.step(stop);
    if (r == StepResult::kFailure) {
      out.failure = integ.failure_reason();
      out.failure_kind = integ.failure_kind();
      break;
    }
    const double ta = integ.t_previous(), tb = integ.t();
    for (double theta : {0.25, 0.5, 0.75}) {
      const double tm = ta + theta * (tb - ta);
      double ys[16];
      integ.interpolate(tm, ys, nullptr);
      out.dense_error = std::max(out.dense_error, max_error(p, tm, ys));
    }
    if (measure_after && r == StepResult::kStep) {
      out.step_after_restart = integ.last_step();
      measure_after = false;
    }
    t = tb;
    if (r == StepResult::kRoot) {
      out.event_times.push_back(t);
      out.event_state_error = std::max(out.event_state_error, max_error(p, t, integ.y()));
      std::copy(integ.y(), integ.y() + p.size(), y);
      integ.reset(t, y);
    } else if (r == StepResult::kStop && restart_pending && t >= t_restart) {
      restart_pending = false;
      out.step_before_restart = integ.last_step();
      std::copy(integ.y(), integ.y() + p.size(), y);
      integ.reset(t, y);
      measure_after = true;
    }
  }
  out.error_end = max_error(p, t, integ.y());
  out.stats = integ.stats();
  return out;
}

IntegratorSettings tolerance(double rtol) {
  IntegratorSettings s;
  s.rtol = rtol;
  return s;
}

template <class Path>
class GenericIntegratorTest : public ::testing::Test {
 protected:
  RunResult run_at(const ExactProblem& p, double rtol, double t_restart = -1.0) {
    const std::unique_ptr<Integrator> integ = Path::make(p, tolerance(rtol));
    return run(*integ, p, t_restart);
  }
};
using Paths = ::testing::Types<FastPath, CvodePath>;
TYPED_TEST_SUITE(GenericIntegratorTest, Paths, PathNames);

// The global error at the end is proportional to rtol: within kErrorConstant rtol (measured
// at rtol 1e-6 ... 1e-12: fast up to 15 rtol, CVODE up to 1600 rtol on the oscillator), and
// six decades of rtol give at least four decades of error (measured: six on both paths; single
// rtol pairs can do better by a lucky cancellation, so the span is what is asserted).
TYPED_TEST(GenericIntegratorTest, GlobalErrorFollowsTheTolerance) {
  const LinearDecay decay(2.0);
  const HarmonicOscillator oscillator(2.0 * M_PI, -1.0);  // no event
  for (const ExactProblem* p :
       {static_cast<const ExactProblem*>(&decay), static_cast<const ExactProblem*>(&oscillator)}) {
    std::vector<double> e;
    for (double rtol : {1e-6, 1e-8, 1e-10, 1e-12}) {
      const RunResult r = this->run_at(*p, rtol);
      ASSERT_TRUE(r.failure.empty()) << r.failure;
      EXPECT_LT(r.error_end, TypeParam::kErrorConstant * rtol) << "rtol " << rtol;
      e.push_back(r.error_end);
    }
    EXPECT_LT(e.back(), 1e-4 * e.front());
  }
}

// The interpolant inside every step is as good as the solution at the steps' ends (the fast
// path's 4th-order dense output, CVODE's Nordsieck interpolant): the same bound.
TYPED_TEST(GenericIntegratorTest, DenseOutputFollowsTheTolerance) {
  const HarmonicOscillator oscillator(2.0 * M_PI, -1.0);
  for (double rtol : {1e-6, 1e-8}) {
    const RunResult r = this->run_at(oscillator, rtol);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    EXPECT_LT(r.dense_error, TypeParam::kErrorConstant * rtol) << "rtol " << rtol;
  }
}

// A known event time: y = exp(-2 t) falls to 1/2 at ln 2 / 2. The crossing is located on the
// interpolant, so its time error is the solution's error over |dg/dt| = 1 there.
TYPED_TEST(GenericIntegratorTest, EventTimeIsTheExactOne) {
  const LinearDecay decay(2.0);
  for (double rtol : {1e-6, 1e-10}) {
    const RunResult r = this->run_at(decay, rtol);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    ASSERT_EQ(r.event_times.size(), 1u) << "rtol " << rtol;
    EXPECT_NEAR(r.event_times[0], decay.event_time(), TypeParam::kErrorConstant * rtol)
        << "rtol " << rtol;
    EXPECT_LT(r.event_state_error, TypeParam::kErrorConstant * rtol) << "rtol " << rtol;
  }
}

// A grazing event: sin(w t) rises above 1 - delta only for a time 2 sqrt(2 delta) / w, far
// shorter than a step, so an end-point sign test never sees it. Both paths find it in each of
// the two periods; its time is exact to the solution's error over the slope there,
// |dg/dt| = w sqrt(2 delta) at the crossing. A function whose maximum stays below zero
// (delta < 0) never fires.
TYPED_TEST(GenericIntegratorTest, GrazingEventIsFound) {
  // The solution's own error (kErrorConstant rtol, 1.6e-9 on CVODE) must stay below delta.
  constexpr double kRtol = 1e-12;
  const double omega = 2.0 * M_PI;
  for (double delta : {1e-3, 1e-6, 1e-8}) {
    const HarmonicOscillator p(omega, delta);
    const RunResult r = this->run_at(p, kRtol);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    const double window = 2.0 * std::acos(1.0 - delta) / omega;  // [s] time with g >= 0
    const double mean_step = p.t_end() / static_cast<double>(r.stats.steps);
    if (delta <= 1e-8) EXPECT_GT(mean_step, 10.0 * window) << "delta " << delta;
    ASSERT_EQ(r.event_times.size(), 2u) << "delta " << delta;
    // The solution's error bound (as above) over the slope at the crossing.
    const double time_tol = TypeParam::kErrorConstant * kRtol / (omega * std::sqrt(2.0 * delta));
    EXPECT_NEAR(r.event_times[0], p.event_time(), time_tol) << "delta " << delta;
    EXPECT_NEAR(r.event_times[1], p.event_time() + 2.0 * M_PI / omega, time_tol)
        << "delta " << delta;
  }
  for (double delta : {-1e-6, -1e-3}) {
    const RunResult r = this->run_at(HarmonicOscillator(omega, delta), kRtol);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    EXPECT_TRUE(r.event_times.empty()) << "delta " << delta;
  }
}

// A restart in the middle (as after a valve switch) continues the same solution: the end
// error stays that of an uninterrupted run (the run restarts once more: 2 resets).
TYPED_TEST(GenericIntegratorTest, RestartContinuesTheSolution) {
  const HarmonicOscillator oscillator(2.0 * M_PI, -1.0);
  constexpr double kRtol = 1e-8;
  const RunResult plain = this->run_at(oscillator, kRtol);
  const RunResult restarted = this->run_at(oscillator, kRtol, 0.37 * oscillator.t_end());
  ASSERT_TRUE(restarted.failure.empty()) << restarted.failure;
  EXPECT_EQ(restarted.stats.restarts, plain.stats.restarts + 1);
  EXPECT_LT(restarted.error_end, TypeParam::kErrorConstant * kRtol);
  EXPECT_LT(restarted.error_end, 3.0 * plain.error_end + 10.0 * kRtol);
}

// The fast path resumes after a restart with the step size the dynamics allowed before it
// (a restart costs one right-hand side, not a new step-size search).
TEST(FastIntegratorGeneric, RestartKeepsTheStepSize) {
  const HarmonicOscillator oscillator(2.0 * M_PI, -1.0);
  FastIntegrator integ(oscillator, tolerance(1e-8));
  const RunResult r = run(integ, oscillator, 0.37 * oscillator.t_end());
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  ASSERT_GT(r.step_before_restart, 0.0);
  EXPECT_GT(r.step_after_restart, 0.5 * r.step_before_restart);
}

// The observed order of the fast path's Dormand-Prince 5(4) at fixed steps on the oscillator
// (two periods, 32 to 128 steps per period): 5 (measured 5.0).
TEST(FastIntegratorGeneric, ObservedOrderIsFiveOnTheOscillator) {
  const HarmonicOscillator oscillator(2.0 * M_PI, -1.0);
  std::vector<double> e;
  for (int per_period : {32, 64, 128}) {
    IntegratorSettings s;
    s.fixed_step = 1.0 / per_period;
    FastIntegrator integ(oscillator, s);
    const RunResult r = run(integ, oscillator);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    EXPECT_EQ(r.stats.steps, 2 * per_period);
    e.push_back(r.error_end);
  }
  for (size_t i = 0; i + 1 < e.size(); ++i) {
    const double order = std::log2(e[i] / e[i + 1]);
    EXPECT_GE(order, 4.5) << "e = " << e[i] << ", " << e[i + 1];
    EXPECT_LE(order, 5.5) << "e = " << e[i] << ", " << e[i + 1];
  }
}

// Systems no integrator can step: a right-hand side that is NaN everywhere, and one that calls
// every state non-physical. Each run must end with a failure status, within its work budget.
class NanSystem final : public OdeSystem {
 public:
  int size() const override { return 1; }
  int num_events() const override { return 0; }
  bool rhs(double, const double*, double* ydot) const override {
    ydot[0] = std::nan("");
    return true;
  }
  void events(double, const double*, double*) const override {}
  void event_rates(double, const double*, const double*, double*) const override {}
  void scales(double* s) const override { s[0] = 1.0; }
};
class NonPhysicalSystem final : public OdeSystem {
 public:
  int size() const override { return 1; }
  int num_events() const override { return 0; }
  bool rhs(double, const double*, double*) const override { return false; }
  void events(double, const double*, double*) const override {}
  void event_rates(double, const double*, const double*, double*) const override {}
  void scales(double* s) const override { s[0] = 1.0; }
};

TYPED_TEST(GenericIntegratorTest, EveryRunEndsWithAFailureWithinItsBudget) {
  const NanSystem nan_system;
  const NonPhysicalSystem non_physical;
  for (const OdeSystem* s :
       {static_cast<const OdeSystem*>(&nan_system), static_cast<const OdeSystem*>(&non_physical)}) {
    for (long budget : {5L, 1000L}) {
      IntegratorSettings o;
      o.max_steps = budget;
      const std::unique_ptr<Integrator> integ = TypeParam::make(*s, o);
      const double y0 = 1.0;
      integ->reset(0.0, &y0);
      StepResult r = StepResult::kStep;
      int calls = 0;
      while (r != StepResult::kFailure && calls < 100) {
        r = integ->step(1.0);
        ++calls;
      }
      EXPECT_EQ(r, StepResult::kFailure);
      EXPECT_FALSE(integ->failure_reason().empty());
      const IntegratorStats st = integ->stats();
      EXPECT_LE(st.steps + st.rejected_steps, budget + 10) << integ->failure_reason();
    }
  }
  // The right-hand-side budget ends a run that would otherwise go on (tiny tolerance).
  const HarmonicOscillator oscillator(2.0 * M_PI, -1.0);
  IntegratorSettings o = tolerance(1e-12);
  o.max_rhs_evaluations = 500;
  const std::unique_ptr<Integrator> integ = TypeParam::make(oscillator, o);
  const RunResult r = run(*integ, oscillator);
  EXPECT_EQ(r.failure_kind, FailureKind::kWorkBudget) << r.failure;
  EXPECT_LE(r.stats.rhs_evaluations, 500 + 50);
}

// An rtol outside what the path can honour is refused with a status, at once.
TYPED_TEST(GenericIntegratorTest, UnusableTolerancesAreRefused) {
  const LinearDecay decay(2.0);
  for (double rtol : {std::nan(""), 1.5, -1e-8, 0.0, 1e-300}) {
    const std::unique_ptr<Integrator> integ = TypeParam::make(decay, tolerance(rtol));
    const double y0 = 1.0;
    integ->reset(0.0, &y0);
    StepResult r = StepResult::kStep;
    for (int calls = 0; r != StepResult::kFailure && calls < 1000; ++calls) r = integ->step(1.0);
    EXPECT_EQ(r, StepResult::kFailure) << "rtol " << rtol;
    EXPECT_LE(integ->stats().steps, 10) << "rtol " << rtol;
  }
}

}  // namespace generic
}  // namespace
}  // namespace paa
