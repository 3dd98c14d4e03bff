// CVODES forward sensitivities of the energy per cycle against central finite differences of
// simulate() on the same smooth scenario (kinematic sine, valve held in one state).
#include "optim/forward_sensitivity.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/model.h"
#include "core/parameters.h"
#include "core/scenario.h"
#include "tests/reference_problems.h"

namespace paa {
namespace {

double mean_energy(const SimulationResult& r) {
  double s = 0;
  for (double e : r.kinematic_figures.energy_per_cycle) s += e;
  return s / r.kinematic_figures.energy_per_cycle.size();
}

// The reference sine (2 cycles, 0.5 m/s peak) with the valve open throughout (a replayed
// "open" command from t = 0: no relay).
Scenario open_valve_sine() {
  Scenario s = testing::reference_sine();
  s.valve_replay = ValveSchedule{{0.0}, {1}};
  return s;
}

TEST(ForwardSensitivity, MatchesCentralDifferencesValveOpen) {
  const Scenario s = open_valve_sine();
  constexpr double kRtol = 1e-10;
  const KinematicSensitivity ks = kinematic_sensitivity(s, true, kRtol);
  ASSERT_TRUE(ks.ok) << ks.message;
  ASSERT_EQ(ks.energy_per_cycle.size(), 2u);
  SimulationOptions o;
  o.integrator = IntegratorKind::kCvode;
  o.settings.rtol = kRtol;
  const SimulationResult r0 = simulate(s, o);
  ASSERT_TRUE(r0.ok()) << r0.message;
  ASSERT_EQ(r0.valve_switches, 1);  // the replayed command opens it once, at t = 0
  // Our own loop integrates the same model: same energies to the integration tolerance.
  for (int c = 0; c < 2; ++c) {
    EXPECT_NEAR(ks.energy_per_cycle[c], r0.kinematic_figures.energy_per_cycle[c],
                1e-6 * std::abs(r0.kinematic_figures.energy_per_cycle[c]));
  }
  const double e0 = mean_energy(r0);
  ASSERT_GT(e0, 0.1);  // a dissipative loop [J]
  // Central differences, relative step 1e-3 (noise ~1e-9 / 1e-3 = 1e-6, truncation ~1e-6).
  constexpr double kStep = 1e-3;
  for (int j = 0; j < kNumSmoothParameters; ++j) {
    const auto p = static_cast<SensitivityParameter>(j);
    const double p0 = parameter_value(s, p);
    const SimulationResult rp = simulate(with_parameter(s, p, p0 * (1 + kStep)), o);
    const SimulationResult rm = simulate(with_parameter(s, p, p0 * (1 - kStep)), o);
    ASSERT_TRUE(rp.ok() && rm.ok());
    const double fd = (mean_energy(rp) - mean_energy(rm)) / (2 * kStep * p0);
    const double cv = 0.5 * (ks.d_energy[0][j] + ks.d_energy[1][j]);
    // Normalised sensitivities agree to 1 % of the value or 1e-4 (the heat transfer one is
    // ~4e-3, where the FD's 1e-6 noise is relatively largest).
    const double cv_n = cv * p0 / e0, fd_n = fd * p0 / e0;
    EXPECT_NEAR(cv_n, fd_n, 1e-2 * std::abs(fd_n) + 1e-4) << sensitivity_parameter_name(p);
  }
  // Exact: the friction enters only the Coulomb force, so dE/df_f = loop integral of
  // sign(zdot) dz = 4 a per cycle.
  const double friction_derivative =
      0.5 * (ks.d_energy[0][static_cast<int>(SensitivityParameter::kFriction)] +
             ks.d_energy[1][static_cast<int>(SensitivityParameter::kFriction)]);
  EXPECT_NEAR(friction_derivative, 4 * s.drive.sine.amplitude, 1e-6);
}

TEST(ForwardSensitivity, SealedValveHasNoValveSensitivity) {
  Scenario s = testing::reference_sine();
  s.drive.sine.cycles = 1;
  const KinematicSensitivity ks = kinematic_sensitivity(s, false, 1e-9);
  ASSERT_TRUE(ks.ok) << ks.message;
  // The closed valve's area and discharge coefficient do not enter the rhs: exactly zero.
  EXPECT_EQ(ks.d_energy[0][static_cast<int>(SensitivityParameter::kValveArea)], 0.0);
  EXPECT_EQ(ks.d_energy[0][static_cast<int>(SensitivityParameter::kDischarge)], 0.0);
  // Closed valve: the loop is the friction work 4 a f_f plus the (positive) heat-transfer loss.
  EXPECT_GT(ks.energy_per_cycle[0], 4 * s.drive.sine.amplitude * s.device.friction - 1e-9);
}

}  // namespace
// Every sensitivity parameter and every model parameter is a registry key (core/parameters.h).
TEST(SensitivityParameters, EachNamesARegistryKey) {
  for (int j = 0; j <= static_cast<int>(SensitivityParameter::kHysteresis); ++j) {
    const char* key = sensitivity_parameter_name(static_cast<SensitivityParameter>(j));
    EXPECT_NE(find_parameter(key), nullptr) << key;
  }
  for (int p = 0; p < kNumModelParameters; ++p) {
    const char* key = model_parameter_key(static_cast<ModelParameter>(p));
    EXPECT_NE(find_parameter(key), nullptr) << key;
    EXPECT_EQ(kModelParameterKeys.find(key), static_cast<ModelParameter>(p)) << key;
  }
}

// A sensitivity parameter's value is its registry key's, on the scenario and set on it; its
// name table works both ways.
TEST(SensitivityParameters, ValuesGoThroughTheRegistryKey) {
  const Scenario s = make_scenario(default_config());
  for (int j = 0; j <= static_cast<int>(SensitivityParameter::kHysteresis); ++j) {
    const auto p = static_cast<SensitivityParameter>(j);
    const char* key = sensitivity_parameter_name(p);
    EXPECT_EQ(kSensitivityParameterKeys.find(key), p) << key;
    EXPECT_EQ(parameter_value(s, p), parameter_value(s, std::string_view(key))) << key;
    const double v = 1.25 * parameter_value(s, p) + 1e-3;
    const Scenario r = with_parameter(s, p, v);
    EXPECT_EQ(parameter_value(r, p), v) << key;
    EXPECT_EQ(parameter_value(r, std::string_view(key)), v) << key;
  }
  const Scenario r = with_parameter(s, SensitivityParameter::kInitialPressure, 4e5);
  EXPECT_EQ(r.initial.pressure_C, 4e5);
  EXPECT_EQ(r.initial.pressure_D, 4e5);
}

}  // namespace paa
