// Tests of core/measurement.h (sensor lag, channel delay) and of the switchable effects of
// core/device.h that the diagnosis names (seal and rod leakage, valve delay, viscous
// friction, dead volume, piston inertia, convective heat transfer), each against the law it
// stands for.
#include "core/measurement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/config.h"
#include "core/model.h"
#include "core/simulate.h"
#include "core/valve_flow.h"

namespace paa {
namespace {

// interpolate_linear with a hint finds the interval a row-by-row walk from the hint finds (its
// forward search gallops): checked on a dense uneven table with repeated times, read at sparse,
// dense and repeated times, against the walk written out here.
TEST(InterpolateLinear, HintedSearchFindsTheIntervalOfARowByRowWalk) {
  std::vector<double> t, x;
  double tk = 0.0;
  for (int i = 0; i < 5000; ++i) {
    t.push_back(tk);
    x.push_back(std::sin(0.01 * i) + 1e-3 * i);
    if (i % 97 != 0) tk += 1e-3 * (1.0 + 0.5 * std::sin(0.37 * i));  // every 97th: a repeat
  }
  auto walked = [&](double at, size_t* hint) {
    if (at <= t.front()) return x.front();
    if (at >= t.back()) return x.back();
    size_t i = *hint;
    if (i >= t.size() - 1 || t[i] > at) {
      i = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin()) - 1;
    } else {
      while (i + 1 < t.size() - 1 && t[i + 1] <= at) ++i;
    }
    *hint = i;
    const double w = (at - t[i]) / (t[i + 1] - t[i]);
    return x[i] + w * (x[i + 1] - x[i]);
  };
  for (double spacing : {7.3e-5, 1e-3, 0.0213, 0.5}) {
    size_t hint = 0, hint_walked = 0;
    for (double at = -0.01; at < t.back() + 0.02; at += spacing) {
      for (int repeat = 0; repeat < 2; ++repeat) {
        const double v = interpolate_linear(t, x, at, &hint);
        EXPECT_EQ(v, walked(at, &hint_walked)) << at;
        EXPECT_EQ(hint, hint_walked) << at;
      }
    }
  }
}

TEST(FirstOrderLag, IsExactForARamp) {
  const double tau = 0.05;
  std::vector<double> t, x;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(i * 1e-3 * (1.0 + 0.3 * (i % 3)));  // uneven
    if (i) t.back() = std::max(t.back(), t[i - 1] + 1e-4);
    x.push_back(2.0 * t.back());
  }
  const std::vector<double> y = first_order_lag(t, x, tau);
  for (size_t i = 0; i < t.size(); ++i) {
    // tau y' = 2 t - y, y(0) = 0: y = 2 (t - tau (1 - exp(-t / tau))).
    const double exact = 2.0 * (t[i] - tau * (1.0 - std::exp(-t[i] / tau)));
    EXPECT_NEAR(y[i], exact, 1e-12) << i;
  }
  EXPECT_EQ(first_order_lag(t, x, 0.0), x);
}

TEST(FirstOrderLag, AttenuatesASineAsTheTransferFunctionSays) {
  const double tau = 0.05, f = 5.0, w = 2.0 * M_PI * f;
  std::vector<double> t, x;
  for (int i = 0; i <= 40000; ++i) {
    t.push_back(i * 1e-4);
    x.push_back(std::sin(w * t.back()));
  }
  const std::vector<double> y = first_order_lag(t, x, tau);
  double peak = 0.0;
  for (size_t i = 20000; i < y.size(); ++i) peak = std::max(peak, std::abs(y[i]));
  EXPECT_NEAR(peak, 1.0 / std::sqrt(1.0 + w * w * tau * tau), 1e-4);  // |1 / (1 + i w tau)|
}

TEST(ChannelDelay, ShiftsTheChannelByTheDelay) {
  const double delay = 0.0123;
  std::vector<double> rows;
  for (int i = 1; i <= 500; ++i) rows.push_back(i * 1e-3);
  const std::vector<double> times = measurement_times(rows, delay, 0.0, 0.5);
  // Both the rows and the rows shifted by the delay (inside the run) are listed, sorted.
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
  EXPECT_EQ(times.size(), rows.size() + 488u);  // rows 13..500 ms minus the delay are > 0
  std::vector<Sample> samples(times.size() + 1);
  samples[0].t = 0.0;
  for (size_t i = 0; i < times.size(); ++i) samples[i + 1].t = times[i];
  for (Sample& s : samples) s.p_C = 1e5 * std::sin(7.0 * s.t);
  EffectValues e;
  e.set(effect_parameter("channel_delay.delay_p"), delay);
  const std::vector<double> y = measure_channel(samples, Quantity::kPressureC, rows, e);
  for (size_t i = 0; i < rows.size(); ++i) {
    const double expect = rows[i] - delay > 0 ? 1e5 * std::sin(7.0 * (rows[i] - delay))
                                              : samples[0].p_C;  // before the start: held
    EXPECT_NEAR(y[i], expect, 1e-9) << rows[i];
  }
  // The force channel has no delay here.
  for (Sample& s : samples) s.F_e = s.p_C;
  const std::vector<double> F = measure_channel(samples, Quantity::kForce, rows, e);
  for (size_t i = 0; i < rows.size(); ++i) EXPECT_NEAR(F[i], 1e5 * std::sin(7.0 * rows[i]), 1e-9);
}

// A still piston (constant table drive) with the valve held closed by a replayed command.
Scenario still_piston(double p_C, double p_D, double duration) {
  Scenario sc;
  sc.device = default_config().device;
  sc.device.heat_transfer_coefficient = 0.0;
  sc.initial = {p_C, p_D, 292.0, 292.0};
  sc.drive.kind = DriveKind::kTable;
  sc.drive.table.t = {0.0, 0.5 * duration, duration};
  sc.drive.table.z = {0.02, 0.02, 0.02};
  sc.valve_replay = ValveSchedule{{0.0}, {0}};
  return sc;
}

constexpr double kRateTol = 2e-3;  // [-] relative: 1 ms of a ~100 ms decay changes the rate

TEST(EffectModel, SealLeakageEqualisesAtTheOrificeRate) {
  Scenario sc = still_piston(0.6e6, 0.4e6, 2.0);
  sc.effects.set(effect_parameter("seal_leakage.leak_area"), 8e-8);
  SimulationOptions so;
  so.settings.rtol = 1e-10;
  so.output_times = {1e-4, 1.0, 2.0};
  Trajectory tr;
  ASSERT_TRUE(simulate(sc, so, &tr).ok());
  const Gas g;
  const FlowConstants fc(g.kappa, g.R, ModelOptions().linear_flow_ratio);
  const double mdot = orifice_flow(fc, 8e-8, 0.6e6, 292.0, 0.4e6, 292.0);  // eq (19), C_d = 1
  EXPECT_NEAR((tr.samples[0].m_C - tr.samples[1].m_C) / 1e-4 / mdot, 1.0, kRateTol);
  EXPECT_NEAR((tr.samples[1].m_D - tr.samples[0].m_D) / 1e-4 / mdot, 1.0, kRateTol);
  // Equalised after a while (valve closed all along), mass conserved.
  EXPECT_LT(std::abs(tr.samples[3].p_C - tr.samples[3].p_D), 100.0);
  EXPECT_NEAR(tr.samples[3].m_C + tr.samples[3].m_D, tr.samples[0].m_C + tr.samples[0].m_D, 1e-12);
  // Without the leak nothing moves.
  sc.effects.set(effect_parameter("seal_leakage.leak_area"), 0.0);
  ASSERT_TRUE(simulate(sc, so, &tr).ok());
  EXPECT_NEAR(tr.samples[3].p_C, 0.6e6, 1e-3);
}

TEST(EffectModel, RodLeakageLosesMassAtTheOrificeRate) {
  Scenario sc = still_piston(0.5e6, 0.5e6, 1.0);
  sc.effects.set(effect_parameter("rod_leakage.leak_area"), 5e-9);
  SimulationOptions so;
  so.settings.rtol = 1e-10;
  so.output_times = {1e-4, 1.0};
  Trajectory tr;
  ASSERT_TRUE(simulate(sc, so, &tr).ok());
  const Gas g;
  const Ambient a;
  const FlowConstants fc(g.kappa, g.R, ModelOptions().linear_flow_ratio);
  const double mdot = orifice_flow(fc, 5e-9, 0.5e6, 292.0, a.pressure, a.temperature);
  EXPECT_NEAR((tr.samples[0].m_D - tr.samples[1].m_D) / 1e-4 / mdot, 1.0, kRateTol);
  EXPECT_DOUBLE_EQ(tr.samples[2].m_C, tr.samples[0].m_C);  // C sealed from D and ambient
  EXPECT_LT(tr.samples[2].p_D, 0.5e6 - 1e4);
}

TEST(EffectModel, ValveDelayPostponesEverySwitch) {
  Scenario sc = still_piston(0.6e6, 0.4e6, 0.3);
  sc.valve_replay = ValveSchedule{{0.0, 0.1, 0.2}, {0, 1, 0}};
  sc.effects.set(effect_parameter("valve_delay.delay"), 3e-3);
  Trajectory tr;
  SimulationOptions so;
  ASSERT_TRUE(simulate(sc, so, &tr).ok());
  ASSERT_EQ(tr.switch_times.size(), 2u);
  EXPECT_NEAR(tr.switch_times[0], 0.103, 1e-12);
  EXPECT_NEAR(tr.switch_times[1], 0.203, 1e-12);
}

// A closed-valve sine (the gas state does not depend on the force-only effects).
Scenario closed_sine() {
  Scenario sc;
  sc.device = default_config().device;
  sc.drive.kind = DriveKind::kSine;
  sc.drive.sine = {0.04, 1.0, 1};
  sc.valve_replay = ValveSchedule{{0.0}, {0}};
  return sc;
}

TEST(EffectModel, ViscousFrictionAndPistonInertiaAddTheirForces) {
  SimulationOptions so;
  so.settings.rtol = 1e-10;
  so.output_interval = 0.01;
  Trajectory base, visc, mass;
  Scenario sc = closed_sine();
  ASSERT_TRUE(simulate(sc, so, &base).ok());
  sc.effects.set(effect_parameter("viscous_friction.damping"), 200.0);
  ASSERT_TRUE(simulate(sc, so, &visc).ok());
  sc.effects.set(effect_parameter("viscous_friction.damping"), 0.0);
  sc.effects.set(effect_parameter("piston_inertia.mass"), 1.5);
  ASSERT_TRUE(simulate(sc, so, &mass).ok());
  ASSERT_EQ(base.samples.size(), visc.samples.size());
  const double w = 2.0 * M_PI;
  for (size_t i = 0; i < base.samples.size(); ++i) {
    const double t = base.samples[i].t;
    EXPECT_NEAR(visc.samples[i].F_e - base.samples[i].F_e, 200.0 * base.samples[i].zdot, 1e-6);
    const double zddot = 0.04 * w * w * std::cos(w * t);  // z = a (1 - cos w t)
    EXPECT_NEAR(mass.samples[i].F_e - base.samples[i].F_e, 1.5 * zddot, 1e-6) << t;
    EXPECT_NEAR(mass.samples[i].p_C, base.samples[i].p_C, 1e-3);
  }
}

TEST(EffectModel, DeadVolumeAddsToTheChambers) {
  Scenario sc = closed_sine();
  sc.effects.set(effect_parameter("dead_volume.volume_C"), 1e-5);
  sc.effects.set(effect_parameter("dead_volume.volume_D"), 3e-6);
  const Model m(sc.device, sc.effects, sc.options, sc.drive);
  const Model b(sc.device, EffectValues{}, sc.options, sc.drive);
  EXPECT_DOUBLE_EQ(m.geometry().VC0, b.geometry().VC0 + 1e-5);
  EXPECT_DOUBLE_EQ(m.geometry().VD0, b.geometry().VD0 + 3e-6);
  // Same initial pressure in a larger volume: more gas; a smaller pressure swing.
  SimulationOptions so;
  so.output_times = {0.5};
  Trajectory tb, tm;
  ASSERT_TRUE(simulate(sc, so, &tm).ok());
  sc.effects = EffectValues{};
  ASSERT_TRUE(simulate(sc, so, &tb).ok());
  EXPECT_NEAR(tm.samples[0].m_C / tb.samples[0].m_C, (b.geometry().VC0 + 1e-5) / b.geometry().VC0,
              1e-12);
  EXPECT_LT(tm.samples[1].p_C, tb.samples[1].p_C);  // at z = 2a, compressed less
}

TEST(EffectModel, ConvectiveHeatTransferIsAlphaPlusKSpeed) {
  // On the first leg of a triangle the speed is constant: alpha + k |zdot| is one constant.
  Scenario sc;
  sc.device = default_config().device;
  sc.drive.kind = DriveKind::kTriangle;
  sc.drive.triangle = {0.04, 0.25, 1};
  sc.valve_replay = ValveSchedule{{0.0}, {0}};
  sc.effects.set(effect_parameter("convective_heat_transfer.speed_coefficient"), 100.0);
  SimulationOptions so;
  so.settings.rtol = 1e-11;
  so.output_times = {0.1, 0.3};
  Trajectory a, b;
  ASSERT_TRUE(simulate(sc, so, &a).ok());
  sc.effects.set(effect_parameter("convective_heat_transfer.speed_coefficient"), 0.0);
  sc.device.heat_transfer_coefficient += 100.0 * 0.25;
  ASSERT_TRUE(simulate(sc, so, &b).ok());
  for (size_t i = 1; i < a.samples.size(); ++i) {
    EXPECT_NEAR(a.samples[i].T_C, b.samples[i].T_C, 1e-6);
    EXPECT_NEAR(a.samples[i].p_C, b.samples[i].p_C, 1e-2);
  }
}

}  // namespace
}  // namespace paa
