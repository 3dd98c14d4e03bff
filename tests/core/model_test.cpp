// model_test.cpp: the one right-hand side of core/model.h at single states (MODEL.md 2-4):
// mass balance, the adiabatic closed-valve energy rate -p dV/dt, the total energy rate with
// the heat term, the gas law of the Observables, forces() against observe(), and
// pressure_rates() against a finite difference of the pressures along the right-hand side.
#include "core/model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/reference_problems.h"

namespace paa {
namespace {

// A state away from equilibrium: z = 0.02 m on the sine at t = 0.3 s (moving), chambers at
// different pressures and temperatures so that the valve flows and the walls exchange heat.
struct Fixture {
  Scenario sc = testing::reference_sine();
  double t = 0.3;  // [s]
  double y[16] = {};
};

Fixture make_state(double alpha) {
  Fixture f;
  f.sc.device.heat_transfer_coefficient = alpha;
  const Model model(f.sc.device, f.sc.effects, f.sc.options, f.sc.drive);
  InitialState init{0.62e6, 0.41e6, 318.0, 281.0};
  model.initial_state(init, f.t, f.y);  // at z(t), so the volumes are the drive's
  return f;
}

// Sums of terms of size |p dV| ~ 1e3 W cancel to machine precision relative to that size.
constexpr double kRateTol = 1e-13;  // relative to the largest term of the balance

TEST(Model, MassBalanceWithoutRodLeak) {
  for (bool open : {false, true}) {
    Fixture f = make_state(20.0);
    const Model model(f.sc.device, f.sc.effects, f.sc.options, f.sc.drive);
    Mode mode;
    mode.valve_open = open;
    double ydot[16];
    ASSERT_TRUE(model.rhs(f.t, f.y, mode, ydot));
    // dm_C = -mdot, dm_D = +mdot: the same double with opposite signs.
    EXPECT_EQ(ydot[kMassC] + ydot[kMassD], 0.0) << "open = " << open;
    if (open) {
      EXPECT_LT(ydot[kMassC], 0.0) << "p_C > p_D: gas leaves C";
    } else {
      EXPECT_EQ(ydot[kMassC], 0.0);
    }
  }
}

TEST(Model, AdiabaticClosedValveEnergyRateIsMinusPdV) {
  Fixture f = make_state(0.0);
  const Model model(f.sc.device, f.sc.effects, f.sc.options, f.sc.drive);
  Mode mode;  // valve closed
  double ydot[16];
  ASSERT_TRUE(model.rhs(f.t, f.y, mode, ydot));
  const Observables o = model.observe(f.t, f.y, mode);
  ASSERT_GT(std::abs(o.zdot), 0.1);  // the piston moves at this instant
  const ChamberGeometry& g = model.geometry();
  const double dV_C = -g.A1 * o.zdot, dV_D = g.AD * o.zdot;  // eqs (8, 9)
  const double wC = -o.p_C * dV_C, wD = -o.p_D * dV_D;
  EXPECT_NEAR(ydot[kGasC], wC, kRateTol * std::abs(wC));
  EXPECT_NEAR(ydot[kGasD], wD, kRateTol * std::abs(wD));
  EXPECT_EQ(ydot[kHeat], 0.0);
  // The gas work rate integrand: F_gas zdot.
  EXPECT_NEAR(ydot[kWorkGas], o.F_gas * o.zdot, kRateTol * std::abs(o.F_gas * o.zdot));
  // Total: d(U_C + U_D)/dt = (p_C A1 - p_D (A1 - A2)) zdot = (F_gas + p_a A2) zdot.
  const double p_a = f.sc.device.ambient.pressure;
  const double total = (o.F_gas + p_a * g.A2) * o.zdot;
  EXPECT_NEAR(ydot[kGasC] + ydot[kGasD], total, kRateTol * (std::abs(wC) + std::abs(wD)));
}

TEST(Model, EnergyRateWithFlowAndHeat) {
  // Valve open, alpha > 0: the enthalpy terms cancel between the chambers (eq 17), so
  // dU_C + dU_D = -p_C dV_C - p_D dV_D - (Q_C + Q_D) and ydot[kHeat] = Q_C + Q_D.
  Fixture f = make_state(20.0);
  const Model model(f.sc.device, f.sc.effects, f.sc.options, f.sc.drive);
  Mode mode;
  mode.valve_open = true;
  double ydot[16];
  ASSERT_TRUE(model.rhs(f.t, f.y, mode, ydot));
  const Observables o = model.observe(f.t, f.y, mode);
  const ChamberGeometry& g = model.geometry();
  const double work = o.p_C * g.A1 * o.zdot - o.p_D * g.AD * o.zdot;
  const double enthalpy = std::abs(o.mdot_valve) * f.sc.device.gas.cp * 318.0;
  EXPECT_NEAR(ydot[kGasC] + ydot[kGasD], work - ydot[kHeat],
              kRateTol * (std::abs(work) + enthalpy + std::abs(ydot[kHeat])));
  // The upstream chamber's enthalpy (eq 17): C is upstream, dU_C has -mdot cp T_C.
  const double L_C = o.V_C / g.A1;
  const double A_C = M_PI * g.bore * L_C + 2.0 * g.A1;
  const double Q_C = 20.0 * A_C * (o.T_C - f.sc.device.ambient.temperature);  // eq (12)
  const double want_C = -o.p_C * (-g.A1 * o.zdot) - Q_C - o.mdot_valve * f.sc.device.gas.cp * o.T_C;
  EXPECT_NEAR(ydot[kGasC], want_C, kRateTol * (std::abs(work) + enthalpy));
  // Wetted area of D includes the rod (MODEL.md 2).
  const double L_D = o.V_D / g.AD;
  const double A_D = M_PI * g.bore * L_D + 2.0 * g.AD + M_PI * g.rod_diameter * L_D;
  const double Q_D = 20.0 * A_D * (o.T_D - f.sc.device.ambient.temperature);
  EXPECT_NEAR(ydot[kHeat], Q_C + Q_D, kRateTol * (std::abs(Q_C) + std::abs(Q_D)));
}

TEST(Model, ObservablesFollowTheGasLaw) {
  Fixture f = make_state(20.0);
  const Model model(f.sc.device, f.sc.effects, f.sc.options, f.sc.drive);
  Mode mode;
  const Observables o = model.observe(f.t, f.y, mode);
  const double R = f.sc.device.gas.R;
  constexpr double kGasLawTol = 1e-14;  // relative: a few roundings of a product
  EXPECT_NEAR(o.p_C, o.m_C * R * o.T_C / o.V_C, kGasLawTol * o.p_C);
  EXPECT_NEAR(o.p_D, o.m_D * R * o.T_D / o.V_D, kGasLawTol * o.p_D);
  // The initial state was built from these pressures and temperatures.
  EXPECT_NEAR(o.p_C, 0.62e6, kGasLawTol * 0.62e6);
  EXPECT_NEAR(o.p_D, 0.41e6, kGasLawTol * 0.41e6);
  EXPECT_NEAR(o.T_C, 318.0, kGasLawTol * 318.0);
  EXPECT_NEAR(o.T_D, 281.0, kGasLawTol * 281.0);
  // The volumes at the drive's z (eqs 8, 9).
  const ChamberGeometry& g = model.geometry();
  EXPECT_NEAR(o.V_C, g.VC0 - g.A1 * o.z, 1e-20);
  EXPECT_NEAR(o.V_D, g.VD0 + g.AD * o.z, 1e-20);
  // F_gas of MODEL.md 4 and F_e = F_gas + F_f (no inertia in the baseline).
  const double p_a = f.sc.device.ambient.pressure;
  EXPECT_NEAR(o.F_gas, o.p_C * g.A1 - o.p_D * g.AD - p_a * g.A2, 1e-10);
  EXPECT_EQ(o.F_friction, o.zdot > 0 ? f.sc.device.friction : -f.sc.device.friction);
  EXPECT_EQ(o.F_e, o.F_gas + o.F_friction);
}

TEST(Model, ForcesEqualObserve) {
  for (bool impact : {false, true}) {
    Fixture f = make_state(20.0);
    if (impact) {
      f.sc = testing::reference_impact();
      f.t = 0.0;
    }
    const Model model(f.sc.device, f.sc.effects, f.sc.options, f.sc.drive);
    if (impact) {
      model.initial_state({0.55e6, 0.45e6, 300.0, 290.0}, 0.0, f.y);
      f.y[kPosition] = 0.013;
      f.y[kVelocity] = 3.1;
    }
    for (bool open : {false, true}) {
      Mode mode;
      mode.valve_open = open;
      const Observables o = model.observe(f.t, f.y, mode);
      const ForceState s = model.forces(f.t, f.y, mode);
      EXPECT_EQ(s.F_gas, o.F_gas) << "impact " << impact;
      EXPECT_EQ(s.p_C, o.p_C);
      EXPECT_EQ(s.p_D, o.p_D);
      EXPECT_EQ(s.z, o.z);
      EXPECT_EQ(s.zdot, o.zdot);
      EXPECT_EQ(s.F_friction, o.F_friction);
    }
  }
}

TEST(Model, PressureRatesMatchFiniteDifference) {
  for (bool open : {false, true}) {
    Fixture f = make_state(20.0);
    const Model model(f.sc.device, f.sc.effects, f.sc.options, f.sc.drive);
    Mode mode;
    mode.valve_open = open;
    double ydot[16];
    ASSERT_TRUE(model.rhs(f.t, f.y, mode, ydot));
    double dp_C, dp_D;
    model.pressure_rates(f.t, f.y, ydot, mode, &dp_C, &dp_D);
    // Central difference of p(t, y) along (1, ydot): error h^2/6 p''' ~ 1e-12 relative for
    // h = 1e-6 s (time scales >= 1e-3 s), rounding ~ 1e-16 p / h ~ 1e-10 relative to dp/dt.
    const double h = 1e-6;  // [s]
    double yp[16], ym[16];
    for (int i = 0; i < model.size(); ++i) {
      yp[i] = f.y[i] + h * ydot[i];
      ym[i] = f.y[i] - h * ydot[i];
    }
    const ForceState sp = model.forces(f.t + h, yp, mode), sm = model.forces(f.t - h, ym, mode);
    const double fd_C = (sp.p_C - sm.p_C) / (2.0 * h), fd_D = (sp.p_D - sm.p_D) / (2.0 * h);
    constexpr double kFdTol = 1e-6;  // relative; see the error estimate above
    EXPECT_NEAR(dp_C, fd_C, kFdTol * std::abs(fd_C)) << "open " << open;
    EXPECT_NEAR(dp_D, fd_D, kFdTol * std::abs(fd_D)) << "open " << open;
    EXPECT_GT(std::abs(fd_C), 1e5);  // not a trivial zero: the piston moves at ~0.29 m/s
  }
}

TEST(Model, RejectsNonPhysicalState) {
  Fixture f = make_state(20.0);
  const Model model(f.sc.device, f.sc.effects, f.sc.options, f.sc.drive);
  Mode mode;
  double ydot[16];
  f.y[kMassC] = -1e-6;
  EXPECT_FALSE(model.rhs(f.t, f.y, mode, ydot));
}

}  // namespace
}  // namespace paa
