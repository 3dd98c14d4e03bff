// figures_test.cpp: core/figures.h, the one rule of which figure is defined for which outcome,
// and the physics every defined figure must obey, over many random impacts on both paths:
// the force-stroke efficiency never exceeds 1, the absorbed fraction lies in [0, 1], the work
// to the stop is the impact's kinetic energy; and the figures an outcome leaves undefined are
// std::nullopt, never a number.
#include "core/figures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "core/simulate.h"
#include "tests/reference_problems.h"

namespace paa {
namespace {

ImpactMeasurements some_measurements() {
  ImpactMeasurements m;
  m.body_mass = 5.0;
  m.impact_speed = 5.0;
  m.moving_mass = 5.0;
  m.stopped = true;
  m.z_max = 0.08;
  m.work_to_stop = 62.5;
  m.end_speed = 1.0;
  m.peak_contact_force = 900.0;
  m.peak_reaction_force = 900.0;
  m.peak_gas_force = 885.0;
  m.peak_pressure = 2e6;
  m.duration = 0.05;
  return m;
}

int defined_count(const ImpactFigures& f) {
  int n = 0;
  for (const std::optional<double>* v :
       {&f.stroke_used, &f.peak_deceleration, &f.peak_force, &f.peak_gas_force, &f.rebound_speed,
        &f.dissipated_energy, &f.absorbed_fraction, &f.force_stroke_efficiency, &f.peak_pressure,
        &f.work_to_stop, &f.speed_at_end_stop, &f.contact_time})
    n += v->has_value();
  return n;
}

TEST(Figures, TheRuleOfTheTable) {
  const ImpactMeasurements m = some_measurements();
  for (Outcome o : {Outcome::kSeparated, Outcome::kReturned, Outcome::kAtRest}) {
    const ImpactFigures f = impact_figures(o, m);
    EXPECT_EQ(defined_count(f), 11) << outcome_name(o);  // all but speed_at_end_stop
    EXPECT_FALSE(f.speed_at_end_stop);
    EXPECT_EQ(f.rebound_speed.value(), o == Outcome::kAtRest ? 0.0 : 1.0);
    EXPECT_DOUBLE_EQ(f.dissipated_energy.value(),
                     0.5 * 5.0 * (25.0 - f.rebound_speed.value() * f.rebound_speed.value()));
    EXPECT_DOUBLE_EQ(f.force_stroke_efficiency.value(), 62.5 / (900.0 * 0.08));
  }
  {
    const ImpactFigures f = impact_figures(Outcome::kBottomedOut, m);
    EXPECT_TRUE(f.bottomed_out);
    EXPECT_EQ(defined_count(f), 3);
    EXPECT_TRUE(f.stroke_used && f.work_to_stop && f.speed_at_end_stop);
  }
  ImpactMeasurements moving = m;
  moving.stopped = false;
  EXPECT_EQ(defined_count(impact_figures(Outcome::kTimeLimit, moving)), 0);
  const ImpactFigures cut = impact_figures(Outcome::kTimeLimit, m);
  EXPECT_EQ(defined_count(cut), 2);
  EXPECT_TRUE(cut.stroke_used && cut.work_to_stop);
  for (Outcome o : {Outcome::kIntegratorFailure, Outcome::kTooManySwitches, Outcome::kNonPhysical,
                    Outcome::kWorkBudgetExceeded}) {
    EXPECT_TRUE(is_failure(o));
    EXPECT_EQ(defined_count(impact_figures(o, m)), 0) << outcome_name(o);
    KinematicMeasurements k;
    k.energy_per_cycle = {1.0, 2.0};
    k.cycles = 2;
    const KinematicFigures kf = kinematic_figures(o, k);
    EXPECT_FALSE(kf.peak_force || kf.min_force || kf.peak_pressure_C || kf.peak_pressure_D);
    EXPECT_TRUE(kf.energy_per_cycle.empty());
    EXPECT_EQ(kf.cycles, 2);
  }
}

TEST(Figures, OutcomeNamesAreDistinct) {
  const Outcome all[] = {Outcome::kCompleted,         Outcome::kSeparated,
                         Outcome::kReturned,          Outcome::kAtRest,
                         Outcome::kBottomedOut,       Outcome::kTimeLimit,
                         Outcome::kIntegratorFailure, Outcome::kTooManySwitches,
                         Outcome::kNonPhysical,       Outcome::kWorkBudgetExceeded};
  for (Outcome a : all)
    for (Outcome b : all)
      if (a != b) EXPECT_STRNE(outcome_name(a), outcome_name(b));
  EXPECT_EQ(outcome_of(Status::kOk, false, ImpactEnd::kNone), Outcome::kCompleted);
  EXPECT_EQ(outcome_of(Status::kOk, true, ImpactEnd::kBottomedOut), Outcome::kBottomedOut);
  EXPECT_EQ(outcome_of(Status::kWorkBudgetExceeded, true, ImpactEnd::kSeparated),
            Outcome::kWorkBudgetExceeded);
}

// A random impact over the design space of the suite (the default problem's bounds and
// beyond): body mass, speed, initial pressure, valve area (sealed sometimes), threshold,
// hysteresis, friction, heat transfer, chamber volumes, sometimes a short time limit.
Scenario random_impact(std::mt19937_64& rng) {
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<>(a, b)(rng); };
  auto log_uniform = [&](double a, double b) {
    return std::exp(uniform(std::log(a), std::log(b)));
  };
  Scenario sc = testing::reference_impact();
  const Geometry& g = sc.device.geometry;
  sc.drive.impact.mass = log_uniform(0.5, 60.0);
  sc.drive.impact.speed = log_uniform(0.3, 10.0);
  sc.drive.impact.max_time = uniform(0.0, 1.0) < 0.1 ? uniform(0.002, 0.02) : 10.0;
  // Assumption of the absorbed-fraction bound: p_init >= p_a (the gas pushes the rod out).
  const double p0 = log_uniform(1.2e5, 1.2e6);
  sc.initial = {p0, p0, 292.0, 292.0};
  sc.device.valve_area = uniform(0.0, 1.0) < 0.1 ? 0.0 : log_uniform(0.5e-6, 40e-6);
  sc.controller.force_ref = uniform(0.0, 2000.0);
  sc.controller.hysteresis = log_uniform(1.0, 100.0);
  sc.device.friction = uniform(0.0, 50.0);
  sc.device.heat_transfer_coefficient = std::vector<double>{0.0, 20.0, 200.0}[rng() % 3];
  sc.device.geometry.volume_C0 = uniform(1.1, 5.0) * g.piston_area * g.stroke;
  sc.device.geometry.volume_D0 = log_uniform(2e-6, 5e-5);
  return sc;
}

// kEfficiencyTol: 1/2 M v0^2 = int F_e dz over the way in <= max F_e z_max, equality only for
// a rectangular force; the located peak and stroke carry the integration error (~1e-7
// relative at rtol 1e-8). kEnergyTol: bounds on energies and speeds, the same error.
// kWorkTol: the work to the stop against 1/2 M v0^2, in units of rtol times the work
// integral's scale, the larger of the gas's energy and the impact's (Model::state_scales): a
// light, slow body on a stiff spring has a small kinetic energy next to that scale (measured
// errors up to 0.7 rtol of the scale here, 1.4e-5 relative to the kinetic energy).
constexpr double kEfficiencyTol = 1e-6;
constexpr double kEnergyTol = 1e-6;
constexpr double kWorkTol = 10.0;
constexpr double kRtol = 1e-8;  // the default, IntegratorSettings

void check_impact(const Scenario& sc, const SimulationResult& r, const std::string& what) {
  const ImpactFigures& f = r.impact_figures;
  const double M = sc.drive.impact.mass, v0 = sc.drive.impact.speed;
  const double kinetic = 0.5 * M * v0 * v0;
  const double work_tol = kWorkTol * kRtol * std::max(kinetic, r.energy_start);  // [J]
  EXPECT_EQ(r.outcome, outcome_of(r.status, true, r.impact_end)) << what;
  if (stopped_the_body(r.outcome)) {
    EXPECT_EQ(defined_count(f), 11) << what;
    const double eta = f.force_stroke_efficiency.value();
    EXPECT_GT(eta, 0.0) << what;
    EXPECT_LE(eta, 1.0 + kEfficiencyTol) << what;
    EXPECT_GE(f.absorbed_fraction.value(), -kEnergyTol) << what;
    EXPECT_LE(f.absorbed_fraction.value(), 1.0 + kEnergyTol) << what;
    EXPECT_LE(f.rebound_speed.value(), v0 * (1.0 + kEnergyTol)) << what;
    EXPECT_GT(f.stroke_used.value(), 0.0) << what;
    EXPECT_LT(f.stroke_used.value(), sc.device.geometry.stroke) << what;
    EXPECT_NEAR(f.work_to_stop.value(), kinetic, work_tol) << what;
    EXPECT_GT(f.peak_deceleration.value(), 0.0) << what;
    EXPECT_GE(f.peak_force.value(), f.peak_gas_force.value() - 1e-9) << what;
  } else if (r.outcome == Outcome::kBottomedOut) {
    EXPECT_EQ(defined_count(f), 3) << what;
    EXPECT_EQ(f.stroke_used.value(), sc.device.geometry.stroke) << what;
    EXPECT_GT(f.speed_at_end_stop.value(), 0.0) << what;
    EXPECT_LE(f.speed_at_end_stop.value(), v0 * (1.0 + kEnergyTol)) << what;
    EXPECT_LE(f.work_to_stop.value(), kinetic + work_tol) << what;
  } else if (r.outcome == Outcome::kTimeLimit) {
    EXPECT_LE(defined_count(f), 2) << what;
    EXPECT_FALSE(f.rebound_speed || f.absorbed_fraction || f.force_stroke_efficiency) << what;
  } else {
    EXPECT_TRUE(is_failure(r.outcome)) << what;
    EXPECT_EQ(defined_count(f), 0) << what;
    EXPECT_FALSE(r.message.empty()) << what;
  }
}

TEST(Figures, RandomImpactsKeepThePhysics) {
  constexpr unsigned long long kSeed = 20260909;
  std::printf("Figures.RandomImpactsKeepThePhysics: seed %llu\n", kSeed);
  std::mt19937_64 rng(kSeed);
  int outcomes[10] = {};
  for (int i = 0; i < 400; ++i) {
    const Scenario sc = random_impact(rng);
    SimulationOptions o;
    o.settings.rtol = kRtol;
    o.max_valve_switches = 20000;
    // Every eighth impact also on CVODE (slower per run).
    for (IntegratorKind kind : {IntegratorKind::kFast, IntegratorKind::kCvode}) {
      if (kind == IntegratorKind::kCvode && i % 8 != 0) continue;
      o.integrator = kind;
      const SimulationResult r = simulate(sc, o);
      check_impact(sc, r,
                   "seed " + std::to_string(kSeed) + " impact " + std::to_string(i) + " " +
                       integrator_name(kind) + " (" + outcome_name(r.outcome) + ")");
      ++outcomes[static_cast<int>(r.outcome)];
    }
  }
  // The sample covers the outcomes the rule distinguishes.
  EXPECT_GT(outcomes[static_cast<int>(Outcome::kSeparated)], 50);
  EXPECT_GT(outcomes[static_cast<int>(Outcome::kBottomedOut)], 10);
  EXPECT_GT(outcomes[static_cast<int>(Outcome::kTimeLimit)], 5);
  for (int k = 0; k < 10; ++k)
    std::printf("  %s: %d\n", outcome_name(static_cast<Outcome>(k)), outcomes[k]);
}

// The cases the issue found, through simulate(): a bottomed-out impact has no efficiency (it
// reported 1.39) and no peak deceleration that leaves the end stop out; an impact cut by its
// time limit has no rebound speed (it reported the inbound speed) and no efficiency (1.82);
// a failed run has no figures at all (it reported absorbed 0.099, stroke 0).
TEST(Figures, TheIssuesCasesAreUndefined) {
  Scenario heavy = testing::reference_impact();
  heavy.drive.impact.mass = 50.0;
  const SimulationResult b = simulate(heavy);
  EXPECT_EQ(b.outcome, Outcome::kBottomedOut);
  EXPECT_FALSE(b.impact_figures.force_stroke_efficiency);
  EXPECT_FALSE(b.impact_figures.peak_deceleration);

  Scenario cut = testing::reference_impact();
  cut.drive.impact.max_time = 0.01;
  const SimulationResult c = simulate(cut);
  EXPECT_EQ(c.outcome, Outcome::kTimeLimit);
  EXPECT_FALSE(c.impact_figures.rebound_speed);
  EXPECT_FALSE(c.impact_figures.force_stroke_efficiency);

  SimulationOptions few;
  few.settings.max_steps = 5;
  const SimulationResult f = simulate(testing::reference_impact(), few);
  EXPECT_EQ(f.outcome, Outcome::kWorkBudgetExceeded);
  EXPECT_EQ(defined_count(f.impact_figures), 0);
}

}  // namespace
}  // namespace paa
