// simulate_test.cpp: the event loop of core/simulate.h on both integration paths: the
// invariants of MODEL.md 2 (mass, energy with alpha = 0, p V^kappa' sealed and adiabatic,
// equalisation through an open valve), the relay's hysteresis (MODEL.md 5), the sampled and
// delayed controller, valve replay, the sealed device, the impact's energy bookkeeping and end
// conditions (MODEL.md 6), and CVODE against the fast path on every drive.
#include "core/simulate.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/scenario.h"
#include "tests/reference_problems.h"

namespace paa {
namespace {

SimulationOptions options_for(IntegratorKind kind, double rtol) {
  SimulationOptions o;
  o.integrator = kind;
  o.settings.rtol = rtol;
  return o;
}

double rel(double a, double b, double floor = 0.0) {
  return std::abs(a - b) / std::max(std::abs(b), floor);
}

class SimulateTest : public ::testing::TestWithParam<IntegratorKind> {
 protected:
  IntegratorKind kind() const { return GetParam(); }
};

// --- MODEL.md 2 invariants -------------------------------------------------------------------

TEST_P(SimulateTest, MassConservedUnderSineWithSwitching) {
  const Scenario sc = testing::reference_sine();
  Trajectory traj;
  const SimulationResult r = simulate(sc, options_for(kind(), 1e-10), &traj);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GT(r.valve_switches, 20);  // the valve really switches
  // m_C + m_D is a linear invariant of the rhs (dm_C = -dm_D exactly): every Runge-Kutta
  // stage, every BDF/Newton iterate and both interpolants preserve it up to rounding, which
  // accumulates like sqrt(steps) eps: 1e-12 relative at ~1e4 steps.
  constexpr double kMassTol = 1e-12;  // relative
  EXPECT_NEAR(r.mass_end, r.mass_start, kMassTol * r.mass_start);
  for (const Sample& s : traj.samples)
    ASSERT_NEAR(s.m_C + s.m_D, r.mass_start, kMassTol * r.mass_start) << "t = " << s.t;
}

TEST_P(SimulateTest, EnergyClosedWithoutHeatTransfer) {
  // alpha = 0: d(U_C + U_D)/dt = (p_C A1 - p_D (A1 - A2)) zdot = (F_gas + p_a A2) zdot, the
  // enthalpy flux leaving one chamber enters the other (eq 17), so along the trajectory
  //   U(t) - U(0) = work_gas(t) + p_a A2 (z(t) - z(0)),   work_gas = int F_gas zdot dt,
  // whatever the valve does.
  Scenario sc = testing::reference_sine();
  sc.device.heat_transfer_coefficient = 0.0;
  Trajectory traj;
  const SimulationResult r = simulate(sc, options_for(kind(), 1e-10), &traj);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GT(r.valve_switches, 20);
  const double p_a = sc.device.ambient.pressure, A2 = sc.device.geometry.rod_area;
  const Sample& s0 = traj.samples.front();
  double swing = 0.0;  // [J] the largest excursion of U, the scale of the closure error
  for (const Sample& s : traj.samples)
    swing = std::max(swing, std::abs(s.internal_energy - s0.internal_energy));
  ASSERT_GT(swing, 1.0);
  // The closure is an identity of the exact solution; the integrators do not preserve it
  // (the work is a separate state), so it holds to the global error, ~1e2 rtol: 1e-8.
  constexpr double kEnergyTol = 1e-8;  // relative to the swing of U, rtol 1e-10 run
  double worst = 0.0;
  for (const Sample& s : traj.samples) {
    const double closure =
        (s.internal_energy - s0.internal_energy) - (s.work_gas + p_a * A2 * (s.z - s0.z));
    worst = std::max(worst, std::abs(closure) / swing);
  }
  EXPECT_LT(worst, kEnergyTol);
  EXPECT_EQ(r.heat, 0.0);
  // The same on the run's own bookkeeping (the sine returns to z(0) = 0 at its end).
  const Sample& s1 = traj.samples.back();
  EXPECT_NEAR(r.energy_end - r.energy_start, r.work_gas + p_a * A2 * (s1.z - s0.z),
              kEnergyTol * swing);
}

TEST_P(SimulateTest, SealedAdiabaticFollowsPoisson) {
  // Valve closed, alpha = 0: each chamber p V^kappa' = const, kappa' = 1 + R/c_v (MODEL.md 2).
  Scenario sc = testing::sealed_spring();
  sc.device.heat_transfer_coefficient = 0.0;
  // rtol 1e-12: chamber D's absolute tolerance is rtol (U_C + U_D) (Model::state_scales), ~10x
  // its own energy, and the samples come from the interpolants: measured worst 1.2e-9 (fast)
  // and 3.3e-9 (CVODE) on D at rtol 1e-12, 6e-8 / 1e-7 at rtol 1e-10.
  Trajectory traj;
  const SimulationResult r = simulate(sc, options_for(kind(), 1e-12), &traj);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.valve_switches, 0);
  const double k = sc.device.gas.kappa_energy();
  const Geometry& g = sc.device.geometry;
  auto invariant_C = [&](const Sample& s) {
    return s.p_C * std::pow(g.volume_C0 - g.piston_area * s.z, k);
  };
  auto invariant_D = [&](const Sample& s) {
    return s.p_D * std::pow(g.volume_D0 + (g.piston_area - g.rod_area) * s.z, k);
  };
  const double c0 = invariant_C(traj.samples.front()), d0 = invariant_D(traj.samples.front());
  constexpr double kPoissonTol = 1e-8;  // relative, rtol 1e-12 run (see above)
  double z_max = 0.0, worst = 0.0;
  for (const Sample& s : traj.samples) {
    worst = std::max({worst, rel(invariant_C(s), c0), rel(invariant_D(s), d0)});
    z_max = std::max(z_max, s.z);
  }
  EXPECT_GT(traj.samples.size(), 1000u);
  EXPECT_GT(z_max, 0.079);  // the full 2a stroke was swept
  EXPECT_LT(worst, kPoissonTol);
}

// A piston held still at z = 0.02 m (a constant table drive) with p_C != p_D, the relay at
// F_ref = 0 and a tiny dF so that it opens at once and never closes.
Scenario still_piston_open_valve(double alpha, double duration) {
  Scenario sc = testing::reference_sine();
  sc.drive.kind = DriveKind::kTable;
  sc.drive.table.t = {0.0, 0.5 * duration, duration};
  sc.drive.table.z = {0.02, 0.02, 0.02};
  sc.drive.table.source = "still piston";
  sc.controller.force_ref = 0.0;
  sc.controller.hysteresis = 1e-3;
  sc.initial = {0.6e6, 0.3e6, 292.0, 292.0};
  sc.device.heat_transfer_coefficient = alpha;
  return sc;
}

TEST_P(SimulateTest, OpenValveEqualisesPressures) {
  for (double alpha : {0.0, 20.0}) {
    // alpha = 20: the walls' time constant m c_v / (alpha A) is ~1.6 s, so 15 s leaves
    // exp(-9) ~ 1e-4 of the initial temperature deviation (tens of K): below 0.05 K.
    const double duration = alpha > 0 ? 15.0 : 1.0;
    const Scenario sc = still_piston_open_valve(alpha, duration);
    Trajectory traj;
    SimulationOptions o = options_for(kind(), 1e-9);
    o.output_times = {0.001, 0.5, duration};
    const SimulationResult r = simulate(sc, o, &traj);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.valve_switches, 1) << "opens at t = 0 and stays open";
    ASSERT_EQ(traj.samples.size(), 4u);
    const Sample& early = traj.samples[1];
    EXPECT_GT(early.p_C - early.p_D, 1e4);  // not yet equal after 1 ms
    const Sample& end = traj.samples.back();
    // Pressure relaxation time ~1 ms in the linear flow region. With alpha = 0 nothing else
    // moves, so the pressures are equal to the global error by 0.5 s; with alpha > 0 the walls
    // keep changing the chambers' pressures (dp/dt ~ 1e4 Pa/s at first) and the valve follows
    // with its ~1 ms lag, so they are equal only once the temperatures have relaxed (end).
    constexpr double kEqualTol = 1e-7;  // relative, rtol 1e-9
    if (alpha == 0.0) {
      EXPECT_NEAR(traj.samples[2].p_C, traj.samples[2].p_D, kEqualTol * end.p_C) << alpha;
    }
    EXPECT_NEAR(end.p_C, end.p_D, kEqualTol * end.p_C) << alpha;
    EXPECT_NEAR(r.mass_end, r.mass_start, 1e-12 * r.mass_start);
    if (alpha > 0) {
      constexpr double kWallTol = 0.05;  // [K] see the time constant above
      EXPECT_NEAR(end.T_C, sc.device.ambient.temperature, kWallTol);
      EXPECT_NEAR(end.T_D, sc.device.ambient.temperature, kWallTol);
      // And the pressure of the whole gas at T_a: p = (m_C + m_D) R T_a / (V_C + V_D).
      const Geometry& g = sc.device.geometry;
      const double V = g.volume_C0 + g.volume_D0 - g.rod_area * 0.02;
      const double p = r.mass_end * sc.device.gas.R * sc.device.ambient.temperature / V;
      EXPECT_NEAR(end.p_C, p, 2e-4 * p);  // 0.05 K of 292 K
    } else {
      // Adiabatic: the total energy is unchanged (the piston does no work), so the mixed
      // state at equal pressure has p (V_C + V_D) = (R / c_v) U_0 = p_C0 V_C + p_D0 V_D.
      const Geometry& g = sc.device.geometry;
      const double VC = g.volume_C0 - g.piston_area * 0.02;
      const double VD = g.volume_D0 + (g.piston_area - g.rod_area) * 0.02;
      const double p = (0.6e6 * VC + 0.3e6 * VD) / (VC + VD);
      EXPECT_NEAR(end.p_C, p, 1e-8 * p);
      EXPECT_GT(std::abs(end.T_C - end.T_D), 1.0);  // nothing relaxes the temperatures
    }
  }
}

// --- MODEL.md 5: the controller -----------------------------------------------------------

// Samples the run again at `times` (a second run: output times do not change the steps).
Trajectory resample(const Scenario& sc, SimulationOptions o, const std::vector<double>& times) {
  o.output_times = times;
  Trajectory traj;
  const SimulationResult r = simulate(sc, o, &traj);
  EXPECT_TRUE(r.ok()) << r.message;
  return traj;
}

TEST_P(SimulateTest, RelaySwitchesAtItsThresholds) {
  const Scenario sc = testing::reference_triangle();
  const SimulationOptions o = options_for(kind(), 1e-10);
  Trajectory traj;
  const SimulationResult r = simulate(sc, o, &traj);
  ASSERT_TRUE(r.ok()) << r.message;
  // The issue: "the two-cycle triangle (about 400 valve switches)".
  EXPECT_GE(r.valve_switches, 380);
  EXPECT_LE(r.valve_switches, 420);
  ASSERT_EQ(traj.switch_times.size(), static_cast<size_t>(r.valve_switches));
  ASSERT_TRUE(std::is_sorted(traj.switch_times.begin(), traj.switch_times.end()));
  // Every restart recorded, the first at the start; each switch restarts in the new valve
  // state, so the restarts' valve states follow the switch times.
  ASSERT_EQ(traj.restarts.size(), static_cast<size_t>(r.stats.restarts));
  ASSERT_FALSE(traj.restarts.empty());
  EXPECT_EQ(traj.restarts.front().t, r.t_start);
  EXPECT_FALSE(traj.restarts.front().mode.valve_open);
  for (size_t i = 1; i < traj.restarts.size(); ++i) {
    const Restart& x = traj.restarts[i];
    ASSERT_GE(x.t, traj.restarts[i - 1].t) << "restart " << i;
    const auto switched =
        std::upper_bound(traj.switch_times.begin(), traj.switch_times.end(), x.t) -
        traj.switch_times.begin();
    EXPECT_EQ(x.mode.valve_open, switched % 2 == 1) << "restart " << i << " at t = " << x.t;
  }
  const Trajectory at = resample(sc, o, traj.switch_times);
  ASSERT_EQ(at.samples.size(), traj.switch_times.size() + 1);  // plus t = 0
  const double open_at = sc.controller.force_ref + sc.controller.hysteresis;
  const double close_at = sc.controller.force_ref - sc.controller.hysteresis;
  // The crossing is located on the interpolant to ~1e-15 s; |dF/dt| <= ~1e5 N/s here, and the
  // recorded state is the same interpolant: 1e-6 N.
  constexpr double kThresholdTol = 1e-6;  // [N]
  for (size_t i = 0; i < traj.switch_times.size(); ++i) {
    const Sample& s = at.samples[i + 1];
    ASSERT_EQ(s.t, traj.switch_times[i]);
    // The relay starts closed: even switches open the valve, odd ones close it. The sample
    // at a switch time holds the state just before the switch.
    const bool opens = i % 2 == 0;
    EXPECT_EQ(s.valve, opens ? 0 : 1) << "switch " << i;
    EXPECT_NEAR(std::abs(s.F_gas), opens ? open_at : close_at, kThresholdTol)
        << "switch " << i << " at t = " << s.t;
  }
}

TEST_P(SimulateTest, SampledControllerSwitchesOnTicks) {
  for (double delay : {0.0, 3e-4}) {
    Scenario sc = testing::reference_triangle();
    sc.controller.sample_period = 1e-3;
    sc.controller.delay = delay;
    Trajectory traj;
    const SimulationResult r = simulate(sc, options_for(kind(), 1e-9), &traj);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_GT(r.valve_switches, 20);
    const double T_s = sc.controller.sample_period;
    for (double t : traj.switch_times) {
      const double k = (t - delay) / T_s;
      EXPECT_NEAR(k, std::round(k), 1e-9) << "switch at t = " << t << ", delay " << delay;
    }
  }
}

// The minimum dwell (controller.min_dwell) of the ideal relay: no two switches closer than
// the dwell; a switch is either a threshold crossing (outside the dwell) or a change the dwell
// held back, made exactly at its end with |F_gas| still beyond the threshold.
TEST_P(SimulateTest, MinDwellSpacesTheIdealRelaysSwitches) {
  Scenario sc = testing::reference_triangle();
  const SimulationOptions o = options_for(kind(), 1e-10);
  Trajectory free_run;
  const SimulationResult r0 = simulate(sc, o, &free_run);
  ASSERT_TRUE(r0.ok()) << r0.message;
  double shortest = 1e300;
  for (size_t i = 1; i < free_run.switch_times.size(); ++i)
    shortest = std::min(shortest, free_run.switch_times[i] - free_run.switch_times[i - 1]);
  // A dwell 3x the shortest free interval binds (the test would pass vacuously otherwise).
  sc.controller.min_dwell = 3.0 * shortest;
  const double dwell = sc.controller.min_dwell;
  Trajectory traj;
  const SimulationResult r = simulate(sc, o, &traj);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GT(r.valve_switches, 20);
  EXPECT_LT(r.valve_switches, r0.valve_switches);
  const Trajectory at = resample(sc, o, traj.switch_times);
  ASSERT_EQ(at.samples.size(), traj.switch_times.size() + 1);
  const double open_at = sc.controller.force_ref + sc.controller.hysteresis;
  const double close_at = sc.controller.force_ref - sc.controller.hysteresis;
  // 1e-6 N as in RelaySwitchesAtItsThresholds; 1e-9 s: the dwell's end is a time event hit to
  // the loop's resolution (1e-12 s) plus the rounding of a sum of ~400 times.
  constexpr double kThresholdTol = 1e-6;  // [N]
  constexpr double kTimeTol = 1e-9;       // [s]
  int deferred = 0;
  for (size_t i = 0; i < traj.switch_times.size(); ++i) {
    const double F = std::abs(at.samples[i + 1].F_gas);
    const bool opens = i % 2 == 0;  // the relay starts closed
    const double gap = i == 0 ? 1e300 : traj.switch_times[i] - traj.switch_times[i - 1];
    ASSERT_GE(gap, dwell - kTimeTol) << "switch " << i;
    if (std::abs(gap - dwell) < kTimeTol) {
      ++deferred;
      EXPECT_TRUE(opens ? F > open_at - kThresholdTol : F < close_at + kThresholdTol)
          << "deferred switch " << i << ": |F_gas| = " << F;
    } else {
      EXPECT_NEAR(F, opens ? open_at : close_at, kThresholdTol) << "switch " << i;
    }
  }
  EXPECT_GT(deferred, 0);
}

// The sampled relay with a dwell: switches on ticks only, never closer than the dwell.
TEST_P(SimulateTest, MinDwellOfTheSampledRelayKeepsTicks) {
  Scenario sc = testing::reference_triangle();
  sc.controller.sample_period = 1e-3;
  const SimulationOptions o = options_for(kind(), 1e-9);
  const SimulationResult r0 = simulate(sc, o);
  ASSERT_TRUE(r0.ok()) << r0.message;
  sc.controller.min_dwell = 2.5e-3;  // [s] 2.5 ticks: the change waits for the 3rd tick
  Trajectory traj;
  const SimulationResult r = simulate(sc, o, &traj);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GT(r.valve_switches, 10);
  EXPECT_LT(r.valve_switches, r0.valve_switches);
  const double T_s = sc.controller.sample_period;
  for (size_t i = 0; i < traj.switch_times.size(); ++i) {
    const double t = traj.switch_times[i];
    EXPECT_NEAR(t / T_s, std::round(t / T_s), 1e-9) << "switch at t = " << t;
    if (i > 0) EXPECT_GE(t - traj.switch_times[i - 1], 3.0 * T_s - 1e-9) << "switch " << i;
  }
}

TEST_P(SimulateTest, DelayShiftsSwitchesBehindTheCommand) {
  Scenario sc = testing::reference_triangle();
  const double tau = 5e-4;  // [s]
  sc.controller.delay = tau;
  const SimulationOptions o = options_for(kind(), 1e-10);
  Trajectory traj;
  const SimulationResult r = simulate(sc, o, &traj);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GT(r.valve_switches, 20);
  // Each valve transition comes tau after a command, and each command is a threshold
  // crossing of the ideal relay: |F_gas(t_switch - tau)| = F_ref +- dF.
  std::vector<double> commands;
  for (double t : traj.switch_times) commands.push_back(t - tau);
  const Trajectory at = resample(sc, o, commands);
  ASSERT_EQ(at.samples.size(), commands.size() + 1);
  const double open_at = sc.controller.force_ref + sc.controller.hysteresis;
  const double close_at = sc.controller.force_ref - sc.controller.hysteresis;
  for (size_t i = 0; i < commands.size(); ++i) {
    const Sample& s = at.samples[i + 1];
    const double F = std::abs(s.F_gas);
    // 1e-6 N as in RelaySwitchesAtItsThresholds, plus the rounding of t - tau (1e-16 s).
    EXPECT_TRUE(std::abs(F - open_at) < 1e-6 || std::abs(F - close_at) < 1e-6)
        << "switch " << i << " at " << traj.switch_times[i] << ": |F_gas| = " << F
        << " a dead time earlier";
  }
  // Without the delay the run differs (the valve acts late): the delay is really applied.
  Scenario ideal = sc;
  ideal.controller.delay = 0.0;
  Trajectory traj0;
  ASSERT_TRUE(simulate(ideal, o, &traj0).ok());
  EXPECT_GT(std::abs(traj0.switch_times[1] - traj.switch_times[1]), 0.5 * tau);
}

TEST_P(SimulateTest, ValveReplayReproducesTheRelay) {
  const Scenario sc = testing::reference_triangle();
  const SimulationOptions o = options_for(kind(), 1e-10);
  Trajectory relay;
  const SimulationResult r = simulate(sc, o, &relay);
  ASSERT_TRUE(r.ok()) << r.message;
  ValveSchedule vs;
  vs.t.push_back(0.0);
  vs.command.push_back(0);
  for (size_t i = 0; i < relay.switch_times.size(); ++i) {
    vs.t.push_back(relay.switch_times[i]);
    vs.command.push_back(i % 2 == 0 ? 1 : 0);
  }
  Scenario replay_sc = sc;
  replay_sc.valve_replay = vs;
  Trajectory replay;
  const SimulationResult p = simulate(replay_sc, o, &replay);
  ASSERT_TRUE(p.ok()) << p.message;
  EXPECT_EQ(p.valve_switches, r.valve_switches);
  ASSERT_EQ(replay.switch_times.size(), relay.switch_times.size());
  for (size_t i = 0; i < relay.switch_times.size(); ++i)
    EXPECT_NEAR(replay.switch_times[i], relay.switch_times[i], 1e-12) << i;
  // Same valve state at every sample, and the same figures to the global error: both runs
  // stop at the same switch times, only the steps in between differ (rtol 1e-10 runs).
  ASSERT_EQ(replay.samples.size(), relay.samples.size());
  for (size_t i = 0; i < relay.samples.size(); ++i) {
    ASSERT_EQ(replay.samples[i].valve, relay.samples[i].valve) << "t = " << relay.samples[i].t;
    ASSERT_NEAR(replay.samples[i].p_C, relay.samples[i].p_C, 1e-6 * relay.samples[i].p_C);
  }
  constexpr double kReplayTol = 1e-6;  // relative on the figures
  const KinematicFigures &a = r.kinematic_figures, &b = p.kinematic_figures;
  EXPECT_LT(rel(b.peak_pressure_C.value(), a.peak_pressure_C.value()), kReplayTol);
  EXPECT_LT(rel(b.peak_pressure_D.value(), a.peak_pressure_D.value()), kReplayTol);
  EXPECT_LT(rel(b.peak_force.value(), a.peak_force.value()), kReplayTol);
  ASSERT_EQ(b.energy_per_cycle.size(), a.energy_per_cycle.size());
  for (size_t i = 0; i < a.energy_per_cycle.size(); ++i)
    EXPECT_LT(rel(b.energy_per_cycle[i], a.energy_per_cycle[i]), kReplayTol);
}

TEST_P(SimulateTest, SealedDeviceIsValid) {
  for (Scenario sc : {testing::sealed_spring(), testing::reference_impact()}) {
    sc.device.valve_area = 0.0;
    Trajectory traj;
    const SimulationResult r = simulate(sc, options_for(kind(), 1e-9), &traj);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.valve_switches, 0);
    EXPECT_TRUE(traj.switch_times.empty());
    for (const Sample& s : traj.samples) ASSERT_EQ(s.valve, 0);
    EXPECT_EQ(r.mass_end, r.mass_start);  // nothing flows: each mass is constant exactly
  }
}

// --- MODEL.md 6: the impact -----------------------------------------------------------------

// The impact runs at rtol 1e-11: CVODE's global error on the work integrals is ~1e2 rtol
// (measured 1.2e-8 relative at rtol 1e-10, 2.5e-9 at 1e-11; the fast path 5e-10 and 1e-10).
constexpr double kImpactRtol = 1e-11;
constexpr double kImpactEnergyTol = 1e-8;  // relative to 1/2 M v0^2

TEST_P(SimulateTest, ImpactEnergyBookkeeping) {
  // M v dv/dt = -(F_gas + F_f) v: up to the stop, 1/2 M v0^2 = int (F_gas + F_f) dz, and up
  // to the end, 1/2 M (v0^2 - v_r^2) = the absorber's work over the whole contact.
  struct Case {
    double mass, speed;
  };
  for (const Case c : {Case{5.0, 5.0}, Case{2.0, 8.0}, Case{10.0, 3.0}, Case{20.0, 2.0}}) {
    Scenario sc = testing::reference_impact();
    sc.drive.impact.mass = c.mass;
    sc.drive.impact.speed = c.speed;
    const SimulationResult r = simulate(sc, options_for(kind(), kImpactRtol));
    ASSERT_TRUE(r.ok()) << r.message;
    const ImpactFigures& f = r.impact_figures;
    ASSERT_FALSE(f.bottomed_out) << c.mass << " kg at " << c.speed << " m/s";
    ASSERT_NE(r.impact_end, ImpactEnd::kTimeLimit);
    const double kinetic = 0.5 * c.mass * c.speed * c.speed;
    EXPECT_NEAR(f.work_to_stop.value(), kinetic, kImpactEnergyTol * kinetic)
        << c.mass << " kg at " << c.speed << " m/s";
    EXPECT_NEAR(f.dissipated_energy.value(), r.work_gas + r.work_friction,
                kImpactEnergyTol * kinetic);
    EXPECT_NEAR(f.absorbed_fraction.value(), f.dissipated_energy.value() / kinetic, 1e-15);
    EXPECT_GT(f.stroke_used.value(), 0.0);
    EXPECT_LT(f.stroke_used.value(), sc.device.geometry.stroke);
    EXPECT_GT(r.valve_switches, 0);
  }
}

TEST_P(SimulateTest, ImpactBottomsOut) {
  Scenario sc = testing::reference_impact();
  sc.device.valve_area = 1e-4;  // a huge valve: the chambers stay near equal pressure
  sc.controller.force_ref = 1.0;
  sc.controller.hysteresis = 0.5;
  const SimulationResult r = simulate(sc, options_for(kind(), kImpactRtol));
  ASSERT_TRUE(r.ok()) << r.message;
  const ImpactFigures& f = r.impact_figures;
  EXPECT_TRUE(f.bottomed_out);
  EXPECT_EQ(r.impact_end, ImpactEnd::kBottomedOut);
  EXPECT_EQ(f.stroke_used.value(), sc.device.geometry.stroke);
  EXPECT_GT(f.speed_at_end_stop.value(), 1.0);
  // The energy the absorber took before the end stop: 1/2 M (v0^2 - v_end^2).
  const double M = sc.drive.impact.mass, v0 = sc.drive.impact.speed;
  const double taken =
      0.5 * M * (v0 * v0 - f.speed_at_end_stop.value() * f.speed_at_end_stop.value());
  EXPECT_NEAR(f.work_to_stop.value(), taken, kImpactEnergyTol * 0.5 * M * v0 * v0);
  EXPECT_LT(taken, 0.5 * 0.5 * M * v0 * v0);
  // core/figures.h: the end-stop hit is not modelled, so every figure that would include it
  // is undefined (the rebound, the energy dissipated, the peaks), never a number.
  EXPECT_EQ(r.outcome, Outcome::kBottomedOut);
  EXPECT_FALSE(f.dissipated_energy);
  EXPECT_FALSE(f.absorbed_fraction);
  EXPECT_FALSE(f.force_stroke_efficiency);
  EXPECT_FALSE(f.rebound_speed);
  EXPECT_FALSE(f.peak_deceleration);
  EXPECT_FALSE(f.peak_force);
}

TEST_P(SimulateTest, ImpactSeparatesWhenTheGasForceFallsBelowFriction) {
  // Sealed spring at 0.25 MPa: at z = 0 the gas force (p - p_a) A2 = 11.8 N is below the
  // seal friction (15 N), so on the way out the contact force F_gas - f_f reaches zero
  // before the rod is back at z = 0: the body separates.
  Scenario sc = testing::reference_impact();
  sc.device.valve_area = 0.0;
  sc.initial = {0.25e6, 0.25e6, 292.0, 292.0};
  sc.drive.impact = {2.0, 4.0, 10.0};
  const SimulationResult r = simulate(sc, options_for(kind(), kImpactRtol));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.impact_end, ImpactEnd::kSeparated) << impact_end_name(r.impact_end);
  const ImpactFigures& f = r.impact_figures;
  EXPECT_GT(f.rebound_speed.value(), 0.5);
  EXPECT_LT(f.rebound_speed.value(), 4.0);
  EXPECT_GT(f.absorbed_fraction.value(), 0.0);
  EXPECT_LT(f.absorbed_fraction.value(), 1.0);
  const double kinetic = 0.5 * 2.0 * 16.0;
  EXPECT_NEAR(f.work_to_stop.value(), kinetic, kImpactEnergyTol * kinetic);
  EXPECT_NEAR(f.dissipated_energy.value(), r.work_gas + r.work_friction,
              kImpactEnergyTol * kinetic);
}

TEST_P(SimulateTest, ImpactReturnsToZeroWithAStrongSpring) {
  // Sealed and adiabatic at 0.5 MPa: the gas returns to its initial state at z = 0, where
  // (p - p_a) A2 = 31 N > f_f, so contact is kept all the way out. (With alpha = 20 the
  // compressed chamber C loses heat and the expanded D gains it: F_gas at z = 0 drops below
  // f_f and the body separates first; ImpactSeparates... covers that end.)
  Scenario sc = testing::reference_impact();
  sc.device.valve_area = 0.0;
  sc.device.heat_transfer_coefficient = 0.0;
  sc.drive.impact = {2.0, 4.0, 10.0};
  const SimulationResult r = simulate(sc, options_for(kind(), kImpactRtol));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.impact_end, ImpactEnd::kReturned) << impact_end_name(r.impact_end);
  const ImpactFigures& f = r.impact_figures;
  EXPECT_GT(f.rebound_speed.value(), 1.0);
  const double kinetic = 0.5 * 2.0 * 16.0;
  EXPECT_NEAR(f.dissipated_energy.value(), r.work_gas + r.work_friction,
              kImpactEnergyTol * kinetic);
  // The gas spring gives back all it took: the loss is the seal friction, in and out.
  EXPECT_NEAR(r.work_gas, 0.0, kImpactEnergyTol * kinetic);
  // This one combines two event-located quantities (z_max at the stop, v_r at z = 0), each
  // read from the integrator's interpolant: measured 1.4e-8 relative on CVODE, so 3x.
  EXPECT_NEAR(f.dissipated_energy.value(), 2.0 * sc.device.friction * f.stroke_used.value(),
              3.0 * kImpactEnergyTol * kinetic);
}

TEST_P(SimulateTest, ImpactComesToRestWhenFrictionHolds) {
  // At p_a with a huge open valve the gas force stays a few N: a slow body (0.02 J) is
  // stopped by the seal friction in ~1.3 mm and friction (15 N > F_gas) holds it there.
  Scenario sc = testing::reference_impact();
  sc.device.valve_area = 1e-4;
  sc.controller.force_ref = 0.0;
  sc.controller.hysteresis = 1e-3;
  sc.initial = {1e5, 1e5, 292.0, 292.0};
  sc.drive.impact = {1.0, 0.2, 10.0};
  const SimulationResult r = simulate(sc, options_for(kind(), kImpactRtol));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.impact_end, ImpactEnd::kAtRest) << impact_end_name(r.impact_end);
  const ImpactFigures& f = r.impact_figures;
  EXPECT_EQ(f.rebound_speed.value(), 0.0);
  EXPECT_EQ(f.absorbed_fraction.value(), 1.0);
  EXPECT_NEAR(f.work_to_stop.value(), 0.02, kImpactEnergyTol * 0.02);
  // Friction does nearly all of it: z_max ~ E / f_f.
  EXPECT_NEAR(f.stroke_used.value(), 0.02 / 15.0, 0.1 * 0.02 / 15.0);
}

// --- Grazing relay crossings (a threshold just below a force peak) --------------------------

// The peak |F_gas| (the relay's input) and the figure that shows the valve's work: the absorbed
// fraction of an impact, the first cycle's energy of a kinematic drive.
double peak_gas_force(const SimulationResult& r) {
  return r.impact ? r.impact_figures.peak_gas_force.value()
                  : r.kinematic_figures.peak_gas_force.value();
}
double valve_figure(const SimulationResult& r) {
  return r.impact ? r.impact_figures.absorbed_fraction.value()
                  : r.kinematic_figures.energy_per_cycle.at(0);
}

struct GrazingCase {
  std::string name;
  Scenario scenario;
};
// One force peak each: the reference impact, and one cycle of the reference sine and triangle.
std::vector<GrazingCase> grazing_cases() {
  Scenario sine = testing::reference_sine();
  sine.drive.sine.cycles = 1;
  Scenario triangle = testing::reference_triangle();
  triangle.drive.triangle.cycles = 1;
  return {{"impact", testing::reference_impact()}, {"sine", sine}, {"triangle", triangle}};
}

// A user reads the peak |F_gas| of a run with the valve closed and puts the opening threshold
// F_ref + dF a margin below it: the valve must open, for every margin from a few N down to
// 1e-6 of the peak, whatever the steps (near the peak they are far longer than the time the
// force stays above the threshold); and with the threshold above the peak it must not. The
// run's own peak differs from the closed run's by its integration error (the steps differ: the
// fast path shortens them towards a predicted crossing), far below 1e-6 of the peak.
TEST_P(SimulateTest, GrazingRelayCrossingsOpenTheValve) {
  const SimulationOptions o = options_for(kind(), 1e-8);  // the default rtol
  // The integration noise on the figures at rtol 1e-8 (relative): the two paths differ by up
  // to 1e-5 here, CVODE being the noisier.
  constexpr double kNoise = 2e-5;
  for (const GrazingCase& c : grazing_cases()) {
    Scenario closed = c.scenario;
    closed.controller.force_ref = 1e9;  // the relay never opens
    const SimulationResult r0 = simulate(closed, o);
    ASSERT_TRUE(r0.ok()) << c.name << ": " << r0.message;
    ASSERT_EQ(r0.valve_switches, 0) << c.name;
    const double peak = peak_gas_force(r0);
    // The located peak is the exact one to the run's accuracy (CVODE at rtol 1e-12).
    const SimulationResult tight = simulate(closed, options_for(IntegratorKind::kCvode, 1e-12));
    ASSERT_TRUE(tight.ok()) << tight.message;
    EXPECT_NEAR(peak, peak_gas_force(tight), 1e-6 * peak) << c.name;

    std::vector<double> margins;  // [N] from 5 N down to 1e-6 of the peak, 4 per decade
    for (double m = 5.0; m > 1e-6 * peak; m *= std::pow(10.0, -0.25)) margins.push_back(m);
    margins.push_back(1e-6 * peak);
    std::vector<double> figure;
    for (double m : margins) {
      Scenario sc = c.scenario;
      sc.controller.force_ref = peak - m - sc.controller.hysteresis;
      const SimulationResult r = simulate(sc, o);
      ASSERT_TRUE(r.ok()) << c.name << " margin " << m << ": " << r.message;
      EXPECT_GE(r.valve_switches, 1) << c.name << ": threshold " << m << " N below the peak "
                                     << peak << " N, the valve never opened";
      figure.push_back(valve_figure(r));
    }
    // The figures vary continuously with the threshold: towards the peak the valve opens ever
    // later, and each quarter decade of margin changes the figure by less than the one before
    // (measured 0.56 of it on every case and path, the sqrt(margin) law of a threshold
    // touching a smooth maximum), down to the integration noise kNoise. So the
    // figures converge to their limit at the peak, and there is no step on the open side. (At the
    // peak itself the exact model jumps: the valve that opens there stays open until |F_gas| falls
    // 2 dF below, closed-valve runs are not the limit of open ones.)
    constexpr double kShrink = 0.75;  // largest ratio of successive changes allowed
    for (size_t k = 0; k + 2 < figure.size(); ++k) {
      const double d0 = std::abs(figure[k + 1] - figure[k]);
      const double d1 = std::abs(figure[k + 2] - figure[k + 1]);
      EXPECT_LE(d1, kShrink * d0 + kNoise * std::abs(figure[k]))
          << c.name << ": margins " << margins[k] << ", " << margins[k + 1] << ", "
          << margins[k + 2] << " N";
    }
    // And they are the exact model's: at the smallest margin, against CVODE at rtol 1e-11
    // (measured agreement 1e-6 relative; the threshold is within 1e-6 of the peak there, so
    // the reference's own peak error moves its crossing: 1e-4).
    Scenario last = c.scenario;
    last.controller.force_ref = peak - margins.back() - last.controller.hysteresis;
    const SimulationResult ref = simulate(last, options_for(IntegratorKind::kCvode, 1e-11));
    ASSERT_TRUE(ref.ok()) << ref.message;
    EXPECT_NEAR(figure.back(), valve_figure(ref), 1e-4 * std::abs(valve_figure(ref))) << c.name;
    for (double m : {-1e-6 * peak, -1.0}) {  // the threshold above the peak
      Scenario sc = c.scenario;
      sc.controller.force_ref = peak - m - sc.controller.hysteresis;
      const SimulationResult r = simulate(sc, o);
      ASSERT_TRUE(r.ok()) << r.message;
      EXPECT_EQ(r.valve_switches, 0) << c.name << ": threshold " << -m << " N above the peak";
      // The closed run's figure, to the integration noise (its steps differ near the peak).
      EXPECT_NEAR(valve_figure(r), valve_figure(r0), kNoise * std::abs(valve_figure(r0))) << c.name;
    }
  }
}

// --- Every run ends ----------------------------------------------------------------------

// The inputs that hung the suite (issue 8: they made the fast path's step size NaN, or ran
// without end), given to simulate() directly on the built-in default (the config reader's
// range checks are not between them and the kernel here): each must end at once with a
// status, or within its work budget. Each runs in a child process with an alarm, so that a
// hang fails the test instead of stalling the suite.
TEST_P(SimulateTest, HostileInputsEndWithAStatus) {
  struct Case {
    const char* name;
    std::function<void(Scenario&, SimulationOptions&)> apply;
  };
  const Case cases[] = {
      {"[test] speed = 5e-324", [](Scenario& s, auto&) { s.drive.impact.speed = 5e-324; }},
      {"triangle speed = 5e-324",
       [](Scenario& s, auto&) {
         s.drive.kind = DriveKind::kTriangle;
         s.drive.triangle.speed = 5e-324;
       }},
      {"[device] stroke = 5e-324", [](Scenario& s, auto&) { s.device.geometry.stroke = 5e-324; }},
      {"[initial] temperature = 1e308",
       [](Scenario& s, auto&) { s.initial.temperature_C = s.initial.temperature_D = 1e308; }},
      {"[ambient] temperature = 1e308",
       [](Scenario& s, auto&) { s.device.ambient.temperature = 1e308; }},
      {"[gas] R = 1e308", [](Scenario& s, auto&) { s.device.gas.R = 1e308; }},
      {"[device] bore = 1e308", [](Scenario& s, auto&) { s.device.geometry.bore = 1e308; }},
      {"[device] volume_C0 = 1e308",
       [](Scenario& s, auto&) { s.device.geometry.volume_C0 = 1e308; }},
      {"[initial] pressure = 1e-308",
       [](Scenario& s, auto&) { s.initial.pressure_C = s.initial.pressure_D = 1e-308; }},
      {"sample_period = 5e-324", [](Scenario& s, auto&) { s.controller.sample_period = 5e-324; }},
      {"--rtol 1e-300", [](Scenario&, SimulationOptions& o) { o.settings.rtol = 1e-300; }},
      {"paa paper --rtol 1e-300 (a kinematic drive)",
       [](Scenario& s, SimulationOptions& o) {
         s = testing::reference_sine();
         o.settings.rtol = 1e-300;
       }},
      {"--rtol nan", [](Scenario&, SimulationOptions& o) { o.settings.rtol = std::nan(""); }},
      // A quasi-static sine (f = 1e-300 Hz) never reaches its end: the work budget ends it.
      {"sine frequency = 1e-300",
       [](Scenario& s, auto&) {
         s.drive.kind = DriveKind::kSine;
         s.drive.sine.frequency = 1e-300;
       }},
  };
  // A smaller budget than the default (2e7 steps, about 9 s on the last case) keeps the test
  // short; the default bounds every run the same way, only later.
  constexpr long kBudget = 200'000;
  for (const Case& c : cases) {
    Scenario sc = make_scenario(default_config());
    SimulationOptions o = options_for(kind(), 1e-8);
    o.settings.max_steps = kBudget;
    c.apply(sc, o);
    std::fflush(nullptr);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      alarm(60);
      const SimulationResult r = simulate(sc, o);
      const bool bounded = r.stats.steps + r.stats.rejected_steps <= kBudget + 20;
      const bool said = r.ok() || !r.message.empty();
      if (!bounded || !said)
        std::fprintf(stderr, "%s: %s (%s), %ld steps, %ld rejected\n", c.name,
                     outcome_name(r.outcome), r.message.c_str(), r.stats.steps,
                     r.stats.rejected_steps);
      _exit(bounded && said ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status)) << c.name << ": simulate() did not return within 60 s";
    if (WIFEXITED(status)) EXPECT_EQ(WEXITSTATUS(status), 0) << c.name;
  }
}

// The work budget (IntegratorSettings: steps with the rejected ones, rhs evaluations) ends a
// run with work_budget_exceeded and no figures. (That rejected steps count is shown on
// systems that only reject: integrators_test.cpp, EveryRunEndsWithAFailureWithinItsBudget.)
TEST_P(SimulateTest, TheWorkBudgetEndsTheRun) {
  SimulationOptions o = options_for(kind(), 1e-8);
  o.settings.max_steps = 3;
  const SimulationResult r = simulate(testing::reference_triangle(), o);
  EXPECT_EQ(r.outcome, Outcome::kWorkBudgetExceeded) << r.message;
  EXPECT_LE(r.stats.steps + r.stats.rejected_steps, 3 + 20);
  o.settings.max_steps = 20'000'000;
  o.settings.max_rhs_evaluations = 100;
  const SimulationResult q = simulate(testing::reference_triangle(), o);
  EXPECT_EQ(q.outcome, Outcome::kWorkBudgetExceeded) << q.message;
  EXPECT_LE(q.stats.rhs_evaluations, 100 + 60);
  EXPECT_FALSE(q.kinematic_figures.peak_force);
  EXPECT_TRUE(q.kinematic_figures.energy_per_cycle.empty());
}

// The progress of a long run (issue 8): reported every kProgressSteps calls of the integrator's
// step (each makes one step or more), never falling, in [0, 1], and counting the share of the
// work budget used (a budget-ended run ends there, not at the drive's end).
TEST_P(SimulateTest, ProgressIsReportedAndCountsTheWorkBudget) {
  SimulationOptions o = options_for(kind(), 1e-8);
  std::vector<double> seen;
  o.on_progress = [&seen](double f) { seen.push_back(f); };
  Scenario sc = testing::reference_triangle();
  sc.drive.triangle.cycles = 200;  // long enough for several reports
  const SimulationResult full = simulate(sc, o);
  ASSERT_TRUE(full.ok()) << full.message;
  const long steps = full.stats.steps + full.stats.rejected_steps;
  ASSERT_GE(seen.size(), 2u);
  EXPECT_LE(static_cast<long>(seen.size()), steps / kProgressSteps) << steps;
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_GE(seen[i], 0.0);
    EXPECT_LE(seen[i], 1.0);
    if (i > 0) EXPECT_GE(seen[i], seen[i - 1]);
  }
  // A budget of 3 reports' worth of steps: each report counts at least the steps of the calls
  // before it, against the budget (the drive's time alone would say far less).
  seen.clear();
  o.settings.max_steps = 3 * kProgressSteps + 10;
  const SimulationResult cut = simulate(sc, o);
  ASSERT_EQ(cut.outcome, Outcome::kWorkBudgetExceeded) << cut.message;
  ASSERT_FALSE(seen.empty());
  EXPECT_GE(seen.back(), static_cast<double>(seen.size() * kProgressSteps) /
                                 static_cast<double>(o.settings.max_steps) -
                             1e-12);
}

INSTANTIATE_TEST_SUITE_P(BothPaths, SimulateTest,
                         ::testing::Values(IntegratorKind::kFast, IntegratorKind::kCvode),
                         [](const ::testing::TestParamInfo<IntegratorKind>& info) {
                           return std::string(integrator_name(info.param));
                         });

// --- the two paths agree on every drive ------------------------------------------------------

// The same scenario on both paths (the fast path at rtol 1e-9, CVODE at 1e-10): the global
// errors are ~1e2 rtol, so the figures agree to 1e-6 relative (the tolerance the issue asks
// of the fast path).
constexpr double kPathRtol = 1e-9;
constexpr double kPathAgreement = 1e-6;  // relative on every figure

void expect_paths_agree(const Scenario& sc, const std::string& what) {
  const SimulationResult a = simulate(sc, options_for(IntegratorKind::kFast, kPathRtol));
  // CVODE a decade tighter: on the 398-switch triangle its energy per cycle at rtol 1e-9 is
  // 2.6e-6 off (against CVODE at 1e-12; the fast path 7e-9), at 1e-10 2.2e-7.
  const SimulationResult b = simulate(sc, options_for(IntegratorKind::kCvode, 0.1 * kPathRtol));
  ASSERT_TRUE(a.ok()) << what << ": " << a.message;
  ASSERT_TRUE(b.ok()) << what << ": " << b.message;
  EXPECT_EQ(a.valve_switches, b.valve_switches) << what;
  EXPECT_GT(a.valve_switches, 0) << what;
  if (sc.drive.kind == DriveKind::kImpact) {
    const ImpactFigures &f = a.impact_figures, &g = b.impact_figures;
    EXPECT_EQ(a.impact_end, b.impact_end) << what;
    EXPECT_LT(rel(f.stroke_used.value(), g.stroke_used.value()), kPathAgreement) << what;
    EXPECT_LT(rel(f.dissipated_energy.value(), g.dissipated_energy.value()), kPathAgreement)
        << what;
    EXPECT_LT(rel(f.peak_pressure.value(), g.peak_pressure.value()), kPathAgreement) << what;
    EXPECT_LT(rel(f.peak_temperature_C.value(), g.peak_temperature_C.value()), kPathAgreement)
        << what;
    EXPECT_LT(rel(f.peak_temperature_D.value(), g.peak_temperature_D.value()), kPathAgreement)
        << what;
    EXPECT_LT(rel(f.peak_force.value(), g.peak_force.value()), kPathAgreement) << what;
    EXPECT_LT(rel(f.rebound_speed.value(), g.rebound_speed.value(), sc.drive.impact.speed),
              kPathAgreement)
        << what;
    EXPECT_LT(rel(f.contact_time.value(), g.contact_time.value()), kPathAgreement) << what;
  } else {
    const KinematicFigures &f = a.kinematic_figures, &g = b.kinematic_figures;
    EXPECT_LT(rel(f.peak_force.value(), g.peak_force.value()), kPathAgreement) << what;
    EXPECT_LT(rel(f.min_force.value(), g.min_force.value()), kPathAgreement) << what;
    EXPECT_LT(rel(f.peak_pressure_C.value(), g.peak_pressure_C.value()), kPathAgreement) << what;
    EXPECT_LT(rel(f.peak_pressure_D.value(), g.peak_pressure_D.value()), kPathAgreement) << what;
    EXPECT_LT(rel(f.peak_temperature_C.value(), g.peak_temperature_C.value()), kPathAgreement)
        << what;
    EXPECT_LT(rel(f.peak_temperature_D.value(), g.peak_temperature_D.value()), kPathAgreement)
        << what;
    ASSERT_EQ(f.energy_per_cycle.size(), g.energy_per_cycle.size()) << what;
    for (size_t i = 0; i < f.energy_per_cycle.size(); ++i)
      EXPECT_LT(rel(f.energy_per_cycle[i], g.energy_per_cycle[i]), kPathAgreement)
          << what << " cycle " << i;
  }
}

TEST(PathsAgree, Impact) { expect_paths_agree(testing::reference_impact(), "impact"); }
TEST(PathsAgree, Sine) { expect_paths_agree(testing::reference_sine(), "sine"); }
TEST(PathsAgree, Triangle) { expect_paths_agree(testing::reference_triangle(), "triangle"); }
TEST(PathsAgree, TableFromSine) {
  expect_paths_agree(testing::reference_table_from_sine(), "table (sine at 1 kHz)");
}

}  // namespace
// The peak gas temperatures are located inside the steps (the zero of their rate, as the
// pressure peaks): never below the densest sampling of the trajectory (every 20 us), and above
// it by no more than that sampling can miss (0.05 K: T changes by at most ~0.1 K in 20 us
// near its peak on the default impact).
TEST(PeakTemperatures, LocatedInsideTheStepsOnBothPaths) {
  for (const IntegratorKind kind : {IntegratorKind::kFast, IntegratorKind::kCvode}) {
    SimulationOptions o = options_for(kind, 1e-9);
    o.output_interval = 2e-5;  // [s]
    Trajectory trajectory;
    const SimulationResult r = simulate(testing::reference_impact(), o, &trajectory);
    ASSERT_TRUE(r.ok()) << r.message;
    double sampled_C = 0.0, sampled_D = 0.0;
    for (const Sample& s : trajectory.samples) {
      sampled_C = std::max(sampled_C, s.T_C);
      sampled_D = std::max(sampled_D, s.T_D);
    }
    const double peak_C = r.impact_figures.peak_temperature_C.value();
    const double peak_D = r.impact_figures.peak_temperature_D.value();
    EXPECT_GE(peak_C, sampled_C * (1 - 1e-12)) << integrator_name(kind);
    EXPECT_GE(peak_D, sampled_D * (1 - 1e-12)) << integrator_name(kind);
    EXPECT_LT(peak_C - sampled_C, 0.05) << integrator_name(kind);  // [K]
    EXPECT_LT(peak_D - sampled_D, 0.05) << integrator_name(kind);  // [K]
    // Compression heats the gas above its start (292 K): a figure that means what it says.
    EXPECT_GT(peak_D, 400.0);
  }
}

}  // namespace paa
