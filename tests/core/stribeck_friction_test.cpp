// stribeck_friction_test.cpp: the stribeck_friction effect (RECORDINGS.md effect table,
// core/effects.h): the friction law's values at rest, at the Stribeck speed and at a large
// speed, its sign and the off cases, the config table, the impact's energy balance with the
// law in the work state kWorkFriction on both integration paths, and the stick at rest that
// the breakaway force holds.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config.h"
#include "core/model.h"
#include "core/parameters.h"
#include "core/simulate.h"
#include "tests/reference_problems.h"

namespace paa {
namespace {

constexpr int kBreakaway = effect_parameter("stribeck_friction.breakaway_force");
constexpr int kSpeed = effect_parameter("stribeck_friction.stribeck_speed");

Scenario with_stribeck(Scenario sc, double F_s, double v_st) {
  sc.effects.set(kBreakaway, F_s);
  sc.effects.set(kSpeed, v_st);
  return sc;
}

Model model_of(const Scenario& sc) { return Model(sc.device, sc.effects, sc.options, sc.drive); }

// The law is a sum of a few terms of size F_s: exact up to rounding.
constexpr double kLawTol = 1e-12;  // [N]

TEST(StribeckFriction, LawAtRestAtTheStribeckSpeedAndFast) {
  const Scenario sc = with_stribeck(testing::reference_triangle(), 45.0, 0.03);
  const Model m = model_of(sc);
  const double f_f = sc.device.friction;
  ASSERT_TRUE(m.stribeck());
  EXPECT_NEAR(m.friction_level(0.0), 45.0, kLawTol);  // the breakaway force at rest
  EXPECT_NEAR(m.static_friction(), 45.0, kLawTol);
  // At v_st the excess has fallen to 1/e, on both sides (the law is even in zdot).
  EXPECT_NEAR(m.friction_level(0.03), f_f + (45.0 - f_f) / std::exp(1.0), kLawTol);
  EXPECT_NEAR(m.friction_level(-0.03), m.friction_level(0.03), kLawTol);
  // Ten Stribeck speeds on, exp(-100) leaves the Coulomb level.
  EXPECT_NEAR(m.friction_level(0.3), f_f, kLawTol);
  // Monotone from F_s down to f_f when F_s > f_f.
  double last = m.friction_level(0.0);
  for (double v = 0.001; v < 0.2; v += 0.001) {
    const double f = m.friction_level(v);
    ASSERT_LE(f, last) << v;
    ASSERT_GE(f, f_f) << v;
    last = f;
  }
}

TEST(StribeckFriction, UnsetOrEqualBreakawayIsTheCoulombLaw) {
  const Scenario base = testing::reference_triangle();
  const double f_f = base.device.friction;
  for (const Scenario& sc : {with_stribeck(base, 0.0, 0.03), with_stribeck(base, 45.0, 0.0),
                             with_stribeck(base, f_f, 0.03)}) {
    const Model m = model_of(sc);
    for (double v : {0.0, 0.01, 0.03, 0.3}) EXPECT_EQ(m.friction_level(v), f_f) << v;
    EXPECT_EQ(m.static_friction(), f_f);
  }
  // Off, a kinematic run is the baseline's to the bit.
  SimulationOptions o;
  const SimulationResult a = simulate(base, o), b = simulate(with_stribeck(base, 0.0, 0.03), o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.work_friction, b.work_friction);
  EXPECT_EQ(a.work_gas, b.work_gas);
}

TEST(StribeckFriction, ForcesCarryTheSignedLawOnTheDrive) {
  // On the sine the speed passes slowly through the Stribeck range: the friction of forces()
  // is the signed law, the one-sided limit at rest (t = 0, zdot = 0) is +-F_s.
  const Scenario sc = with_stribeck(testing::reference_sine(), 45.0, 0.03);
  const Model m = model_of(sc);
  double y[kMaxStates] = {};
  ASSERT_TRUE(m.initial_state(sc.initial, 0.0, y));
  Mode mode;
  int at_rest = 0, slow = 0;
  for (double t = 0.0; t < 0.8; t += 0.0001) {
    const ForceState f = m.forces(t, y, mode);
    const double s = f.zdot > 0.0 ? 1.0 : (f.zdot < 0.0 ? -1.0 : 0.0);
    EXPECT_NEAR(f.F_friction, s * m.friction_level(f.zdot), kLawTol) << t;
    if (f.zdot != 0.0 && std::abs(f.zdot) < 0.03) ++slow;
    if (f.zdot == 0.0) {  // at rest: the one-sided limits are +-F_s
      ++at_rest;
      EXPECT_NEAR(m.forces(t, y, mode, +1).F_friction, 45.0, kLawTol) << t;
      EXPECT_NEAR(m.forces(t, y, mode, -1).F_friction, -45.0, kLawTol) << t;
    }
  }
  EXPECT_GT(at_rest, 0);
  EXPECT_GT(slow, 0);
}

TEST(StribeckFriction, ConfigTableIsReadAndRoundTrips) {
  const Config c = parse_config(
      "[effects.stribeck_friction]\nbreakaway_force = 40\nstribeck_speed = 0.02\n", "s.toml");
  EXPECT_EQ(c.effects[kBreakaway], 40.0);
  EXPECT_EQ(c.effects[kSpeed], 0.02);
  EXPECT_TRUE(c.effects.active(find_effect("stribeck_friction")));
  EXPECT_EQ(parse_config(to_toml(c), "back.toml").effects, c.effects);
}

TEST(StribeckFriction, AHalfGivenTableIsOffAndSaysSo) {
  // v_st without F_s describes no term: the effect is off (as the Model switches it), the
  // config warns naming the table and the missing parameter, and the value still round-trips.
  const Config c = parse_config("[effects.stribeck_friction]\nstribeck_speed = 0.02\n", "h.toml");
  const int e = find_effect("stribeck_friction");
  EXPECT_FALSE(c.effects.active(e));
  EXPECT_TRUE(c.effects.given(e));
  EXPECT_FALSE(model_of(make_scenario(c)).stribeck());
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("h.toml"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[0].find("stribeck_friction"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[0].find("breakaway_force is 0"), std::string::npos) << c.warnings[0];
  EXPECT_EQ(parse_config(to_toml(c), "back.toml").effects, c.effects);
  // Both given: on, no warning.
  const Config on = parse_config(
      "[effects.stribeck_friction]\nbreakaway_force = 40\nstribeck_speed = 0.02\n", "s.toml");
  EXPECT_TRUE(on.effects.active(e));
  EXPECT_TRUE(on.warnings.empty());
}

// F_s < f_f is a dip below the Coulomb level at low speed, not breakaway friction
// (RECORDINGS.md): the config warns where the value is (as for an implausible value), the
// model computes the law as given, and check_physics (a study's value) warns the same.
TEST(StribeckFriction, ABreakawayForceBelowTheCoulombLevelIsWarnedOf) {
  const Config dip = parse_config(
      "[effects.stribeck_friction]\nbreakaway_force = 5\n"
      "stribeck_speed = 0.02\n",
      "dip.toml");
  ASSERT_EQ(dip.device.friction, 15.0);  // the default device's (MODEL.md table)
  ASSERT_EQ(dip.warnings.size(), 1u);
  EXPECT_NE(dip.warnings[0].find("dip.toml:2:"), std::string::npos) << dip.warnings[0];
  EXPECT_NE(dip.warnings[0].find("breakaway_force"), std::string::npos) << dip.warnings[0];
  EXPECT_NE(dip.warnings[0].find("below [device] friction = 15"), std::string::npos)
      << dip.warnings[0];
  const Model m = model_of(make_scenario(dip));
  ASSERT_TRUE(m.stribeck());
  EXPECT_DOUBLE_EQ(m.friction_level(0.0), 5.0);
  const PhysicsCheck check = check_physics(dip);
  EXPECT_TRUE(check.ok());
  ASSERT_EQ(check.warnings.size(), 1u);
  EXPECT_EQ(check.warnings[0].key, "effects.stribeck_friction.breakaway_force");
  // At the Coulomb level and above: no warning; nor for a table that is off.
  for (const char* text : {"[effects.stribeck_friction]\nbreakaway_force = 15\n"
                           "stribeck_speed = 0.02\n",
                           "[effects.stribeck_friction]\nbreakaway_force = 45\n"
                           "stribeck_speed = 0.02\n",
                           "[effects.stribeck_friction]\nbreakaway_force = 5\n"}) {
    const Config c = parse_config(text, "ok.toml");
    for (const std::string& w : c.warnings)
      EXPECT_EQ(w.find("below [device] friction"), std::string::npos) << w;
  }
}

class StribeckImpact : public ::testing::TestWithParam<IntegratorKind> {};

// As SimulateTest.ImpactEnergyBookkeeping: at rtol 1e-11 the work integrals close to 1e-8 of
// the kinetic energy (CVODE's global error ~1e2 rtol).
constexpr double kImpactRtol = 1e-11;
constexpr double kImpactEnergyTol = 1e-8;  // relative to 1/2 M v0^2

SimulationOptions impact_options(IntegratorKind kind) {
  SimulationOptions o;
  o.integrator = kind;
  o.settings.rtol = kImpactRtol;
  return o;
}

TEST_P(StribeckImpact, EnergyBalanceHoldsWithTheLaw) {
  // A slow impact spends much of its stop below v_st: M v dv/dt = -(F_gas + F_f) v, so up to
  // the stop 1/2 M v0^2 = int (F_gas + F_f) dz with the Stribeck law in F_f.
  Scenario sc = with_stribeck(testing::reference_impact(), 60.0, 0.3);
  sc.drive.impact.mass = 20.0;
  sc.drive.impact.speed = 1.0;
  const SimulationResult r = simulate(sc, impact_options(GetParam()));
  ASSERT_TRUE(r.ok()) << r.message;
  const ImpactFigures& f = r.impact_figures;
  ASSERT_FALSE(f.bottomed_out);
  const double kinetic = 0.5 * 20.0 * 1.0 * 1.0;
  EXPECT_NEAR(f.work_to_stop.value(), kinetic, kImpactEnergyTol * kinetic);
  EXPECT_NEAR(f.dissipated_energy.value(), r.work_gas + r.work_friction,
              kImpactEnergyTol * kinetic);
  EXPECT_GT(r.work_friction, 0.0);
}

TEST_P(StribeckImpact, BothPathsAgreeAndTheBreakawayDissipatesMore) {
  Scenario sc = testing::reference_impact();
  sc.drive.impact.mass = 20.0;
  sc.drive.impact.speed = 1.0;
  const Scenario st = with_stribeck(sc, 60.0, 0.3);
  const SimulationResult a = simulate(sc, impact_options(GetParam()));
  const SimulationResult b = simulate(st, impact_options(GetParam()));
  const SimulationResult other =
      simulate(st, impact_options(GetParam() == IntegratorKind::kFast ? IntegratorKind::kCvode
                                                                      : IntegratorKind::kFast));
  ASSERT_TRUE(a.ok() && b.ok() && other.ok());
  // More friction on the way in: the body stops earlier.
  EXPECT_LT(b.impact_figures.stroke_used.value(), a.impact_figures.stroke_used.value());
  // The two paths at rtol 1e-11 agree to ~1e2 rtol on the stroke (as the energy integrals).
  constexpr double kPathTol = 1e-8;  // relative
  EXPECT_NEAR(b.impact_figures.stroke_used.value(), other.impact_figures.stroke_used.value(),
              kPathTol * b.impact_figures.stroke_used.value());
  EXPECT_EQ(b.impact_end, other.impact_end);
}

INSTANTIATE_TEST_SUITE_P(BothPaths, StribeckImpact,
                         ::testing::Values(IntegratorKind::kFast, IntegratorKind::kCvode),
                         [](const ::testing::TestParamInfo<IntegratorKind>& info) {
                           return std::string(integrator_name(info.param));
                         });

}  // namespace
}  // namespace paa
