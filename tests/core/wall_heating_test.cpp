// wall_heating_test.cpp: the wall_heating effect (RECORDINGS.md effect table, core/effects.h):
// the state layout (two wall temperatures after the drive's states, only when the effect is
// on), the energy balance with the heat the walls store, the limits C_w -> infinity (walls at
// T_a: the baseline) and C_w -> 0 with G = 0 (an adiabatic chamber: Poisson's law of
// SimulateTest.SealedAdiabaticPoissonLaw), the config table and the agreement of both paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/config.h"
#include "core/model.h"
#include "core/simulate.h"
#include "tests/reference_problems.h"

namespace paa {
namespace {

constexpr int kCapacity = effect_parameter("wall_heating.heat_capacity");
constexpr int kConductance = effect_parameter("wall_heating.conductance");

Scenario with_walls(Scenario sc, double C_w, double G) {
  sc.effects.set(kCapacity, C_w);
  sc.effects.set(kConductance, G);
  return sc;
}

SimulationOptions options_for(IntegratorKind kind, double rtol) {
  SimulationOptions o;
  o.integrator = kind;
  o.settings.rtol = rtol;
  return o;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(WallHeating, WallStatesFollowTheDriveOnlyWhenOn) {
  for (const Scenario& base : {testing::reference_sine(), testing::reference_impact()}) {
    const int n = base.drive.kind == DriveKind::kImpact ? kImpactStates : kKinematicStates;
    const Scenario off = with_walls(base, 0.0, 0.3);  // C_w = 0: off whatever G is
    const Model m_off(off.device, off.effects, off.options, off.drive);
    EXPECT_EQ(m_off.size(), n);
    EXPECT_FALSE(m_off.has_walls());
    const Scenario on = with_walls(base, 0.5, 0.3);
    const Model m(on.device, on.effects, on.options, on.drive);
    ASSERT_TRUE(m.has_walls());
    EXPECT_EQ(m.size(), n + kWallStates);
    EXPECT_EQ(m.wall_state(), n);
    double y[kMaxStates] = {};
    ASSERT_TRUE(m.initial_state(on.initial, 0.0, y));
    EXPECT_EQ(y[n], on.device.ambient.temperature);  // T_w(0) = T_a
    EXPECT_EQ(y[n + 1], on.device.ambient.temperature);
    EXPECT_EQ(m.wall_energy(y), 0.0);
    // The polytropic model has no heat flow: no walls.
    Scenario poly = on;
    poly.options.gas_model = GasModel::kPolytropic;
    EXPECT_FALSE(Model(poly.device, poly.effects, poly.options, poly.drive).has_walls());
  }
}

TEST(WallHeating, WallRateIsTheHeatBalanceOfTheWall) {
  // At a state with warm gas and a wall above ambient: C_w dT_w/dt = Q - G (T_w - T_a) with
  // Q = alpha A (T - T_w), the gas's heat loss ydot[kHeat] = Q_C + Q_D.
  const Scenario sc = with_walls(testing::reference_sine(), 0.5, 0.2);
  const Model m(sc.device, sc.effects, sc.options, sc.drive);
  double y[kMaxStates] = {}, ydot[kMaxStates] = {};
  ASSERT_TRUE(m.initial_state({0.62e6, 0.41e6, 318.0, 281.0}, 0.3, y));
  const double T_a = sc.device.ambient.temperature;
  y[m.wall_state()] = T_a + 4.0;
  y[m.wall_state() + 1] = T_a - 2.0;
  Mode mode;
  ASSERT_TRUE(m.rhs(0.3, y, mode, ydot));
  const double stored = 0.5 * (ydot[m.wall_state()] + ydot[m.wall_state() + 1]);
  const double to_ambient = 0.2 * (4.0 - 2.0);
  constexpr double kRateTol = 1e-13;  // relative to the heat flow, a few roundings
  EXPECT_NEAR(stored + to_ambient, ydot[kHeat], kRateTol * std::abs(ydot[kHeat]));
  // The gas exchanges heat with its wall: T_C = 318 K above the wall at T_a + 4, T_D = 281 K
  // below the wall at T_a - 2 (ambient 293.15 K: T_D < T_w,D).
  EXPECT_GT(ydot[m.wall_state()], 0.0);
  EXPECT_LT(ydot[m.wall_state() + 1], 0.0);
}

TEST(WallHeating, ConfigTableIsReadAndRoundTrips) {
  const Config c =
      parse_config("[effects.wall_heating]\nheat_capacity = 0.8\nconductance = 0.05\n", "w.toml");
  EXPECT_EQ(c.effects[kCapacity], 0.8);
  EXPECT_EQ(c.effects[kConductance], 0.05);
  EXPECT_EQ(parse_config(to_toml(c), "back.toml").effects, c.effects);
}

TEST(WallHeating, AConductanceWithoutCapacityIsOffAndSaysSo) {
  // A conductance alone describes no wall state: off, as the Model switches it; the config warns
  // naming the table and heat_capacity; the value round-trips; an impact is the baseline's.
  const Config c = parse_config("[effects.wall_heating]\nconductance = 0.05\n", "g.toml");
  EXPECT_FALSE(c.effects.active(find_effect("wall_heating")));
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("g.toml"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[0].find("heat_capacity is 0"), std::string::npos) << c.warnings[0];
  EXPECT_EQ(parse_config(to_toml(c), "back.toml").effects, c.effects);
  const SimulationResult off = simulate(make_scenario(c));
  const SimulationResult base = simulate(make_scenario(default_config()));
  ASSERT_TRUE(off.ok() && base.ok());
  EXPECT_EQ(off.work_gas, base.work_gas);
}

class WallHeatingRun : public ::testing::TestWithParam<IntegratorKind> {
 protected:
  IntegratorKind kind() const { return GetParam(); }
};

TEST_P(WallHeatingRun, StoredHeatClosesTheEnergyBalance) {
  // d(U_C + U_D)/dt = (F_gas + p_a A2) zdot - (Q_C + Q_D) (SimulateTest.EnergyClosedWithout-
  // HeatTransfer with the heat term), and the heat the gas gives the walls is what they store
  // plus what they pass to ambient: kHeat = C_w sum (T_w - T_a) + int G sum (T_w - T_a) dt.
  // With G = 0 the second part is 0: kHeat - C_w sum T_w is a linear invariant of the
  // right-hand side, which both integrators keep to rounding.
  const Scenario sc = with_walls(testing::reference_sine(), 0.5, 0.0);
  const SimulationResult r = simulate(sc, options_for(kind(), 1e-10));
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GT(r.heat, 1e-3);                 // the gas really heats the walls
  constexpr double kInvariantTol = 1e-10;  // relative to the heat, rounding over ~1e4 steps
  EXPECT_NEAR(r.wall_energy, r.heat, kInvariantTol * r.heat);
  // The gas balance over the run (the sine returns to z = 0): U_end - U_0 = W_gas - heat, to
  // the global error ~1e2 rtol of the swing of U (as SimulateTest).
  const double U0 = r.energy_start;
  constexpr double kEnergyTol = 1e-7;  // relative to U_0 (rtol 1e-10 run)
  EXPECT_NEAR(r.energy_end - U0, r.work_gas - r.heat, kEnergyTol * U0);
  // With a conductance the walls pass part of the heat on: they store less than they took.
  const SimulationResult g = simulate(with_walls(sc, 0.5, 0.5), options_for(kind(), 1e-10));
  ASSERT_TRUE(g.ok()) << g.message;
  EXPECT_LT(g.wall_energy, g.heat);
  EXPECT_GT(g.wall_energy, 0.0);
  EXPECT_NEAR(g.energy_end - g.energy_start, g.work_gas - g.heat, kEnergyTol * U0);
}

TEST_P(WallHeatingRun, InfiniteCapacityIsTheBaseline) {
  // C_w = 1e9 J/K: the walls warm by ~1e-10 K, the run is the baseline's (walls at T_a) to
  // the integrators' tolerance (their step sequences differ: two more error components).
  const Scenario base = testing::reference_sine();
  const SimulationResult a = simulate(base, options_for(kind(), 1e-10));
  const SimulationResult b = simulate(with_walls(base, 1e9, 0.0), options_for(kind(), 1e-10));
  ASSERT_TRUE(a.ok() && b.ok());
  constexpr double kBaselineTol = 1e-7;  // relative, ~1e3 rtol of two rtol 1e-10 runs
  EXPECT_LT(rel(b.heat, a.heat), kBaselineTol);
  EXPECT_LT(rel(b.work_gas, a.work_gas), kBaselineTol);
  EXPECT_LT(rel(b.energy_end, a.energy_end), kBaselineTol);
  EXPECT_LT(rel(b.kinematic_figures.peak_force.value(), a.kinematic_figures.peak_force.value()),
            kBaselineTol);
}

TEST_P(WallHeatingRun, VanishingCapacityWithoutConductanceIsAdiabatic) {
  // The sealed spring of SimulateTest.SealedAdiabaticPoissonLaw, but with alpha at its nominal
  // value: with G = 0 the gas can give its wall only C_w times the temperature swing, so as
  // C_w -> 0 the chamber becomes adiabatic and p V^kappa' constant; the deviation falls in
  // proportion to C_w (10x smaller C_w, ~10x smaller deviation). The baseline (walls at T_a)
  // is far from adiabatic.
  const Scenario sealed = testing::sealed_spring();
  const double k = sealed.device.gas.kappa_energy();
  const Geometry& g = sealed.device.geometry;
  auto deviation = [&](const Scenario& sc) {
    Trajectory traj;
    const SimulationResult r = simulate(sc, options_for(kind(), 1e-11), &traj);
    EXPECT_TRUE(r.ok()) << r.message;
    auto inv = [&](const Sample& s) {
      return s.p_C * std::pow(g.volume_C0 - g.piston_area * s.z, k);
    };
    const double c0 = inv(traj.samples.front());
    double worst = 0.0;
    for (const Sample& s : traj.samples) worst = std::max(worst, rel(inv(s), c0));
    return worst;
  };
  const double baseline = deviation(sealed);
  const double big = deviation(with_walls(sealed, 1e-3, 0.0));
  const double small = deviation(with_walls(sealed, 1e-4, 0.0));
  EXPECT_GT(baseline, 1e-2);
  EXPECT_LT(big, 0.05 * baseline);  // measured 1.1e-3 against 5.0e-2
  EXPECT_LT(small, 0.2 * big);      // first order in C_w (measured ratio 0.102)
}

TEST_P(WallHeatingRun, BothPathsAgree) {
  const Scenario sc = with_walls(testing::reference_sine(), 0.5, 0.1);
  const IntegratorKind other =
      kind() == IntegratorKind::kFast ? IntegratorKind::kCvode : IntegratorKind::kFast;
  const SimulationResult a = simulate(sc, options_for(kind(), 1e-10));
  const SimulationResult b = simulate(sc, options_for(other, 1e-10));
  ASSERT_TRUE(a.ok() && b.ok());
  constexpr double kPathTol = 1e-7;  // relative, ~1e3 rtol
  EXPECT_LT(rel(a.heat, b.heat), kPathTol);
  EXPECT_LT(rel(a.wall_energy, b.wall_energy), kPathTol);
  EXPECT_LT(rel(a.work_gas, b.work_gas), kPathTol);
  EXPECT_EQ(a.valve_switches, b.valve_switches);
}

TEST_P(WallHeatingRun, ImpactWithWallsClosesTheKineticEnergy) {
  Scenario sc = with_walls(testing::reference_impact(), 0.5, 0.1);
  const SimulationResult r = simulate(sc, options_for(kind(), 1e-11));
  ASSERT_TRUE(r.ok()) << r.message;
  const double kinetic = 0.5 * sc.drive.impact.mass * sc.drive.impact.speed * sc.drive.impact.speed;
  constexpr double kImpactEnergyTol = 1e-8;  // as SimulateTest.ImpactEnergyBookkeeping
  EXPECT_NEAR(r.impact_figures.work_to_stop.value(), kinetic, kImpactEnergyTol * kinetic);
  EXPECT_GT(r.wall_energy, 0.0);
}

INSTANTIATE_TEST_SUITE_P(BothPaths, WallHeatingRun,
                         ::testing::Values(IntegratorKind::kFast, IntegratorKind::kCvode),
                         [](const ::testing::TestParamInfo<IntegratorKind>& info) {
                           return std::string(integrator_name(info.param));
                         });

}  // namespace
}  // namespace paa
