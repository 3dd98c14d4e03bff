// Tests of optim/design_problem.h: the problem file's strictness, the built-in default and its
// file, the pre-check of infeasible limits, the evaluation of a design (failed runs are
// infeasible, never NaN), the inner force_ref search and the worker pool.
#include "optim/design_problem.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>

#include "core/parameters.h"
#include "tests/reference_problems.h"

namespace paa {
namespace {

// A minimal valid problem: the paper's device tables by default, two speeds.
const char* kSmallProblem = R"(
[problem]
mass = 3.0
speed_min = 2.0
speed_max = 4.0
speeds = 3
stroke_limit = 0.09
deceleration_limit = 147.09975
pressure_limit = 3e6

[design]
initial_pressure = [0.15e6, 1.0e6]
valve_area = [0.5e-6, 40e-6]
force_ref = [20, 1500]
hysteresis = 10
)";

std::string error_of(const std::string& text) {
  try {
    parse_design_problem(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DesignProblem, ParsesASmallProblem) {
  const DesignProblem p = parse_design_problem(kSmallProblem, "small.toml");
  ASSERT_EQ(p.speeds.size(), 3u);
  EXPECT_DOUBLE_EQ(p.speeds[0], 2.0);
  EXPECT_DOUBLE_EQ(p.speeds[1], 3.0);
  EXPECT_DOUBLE_EQ(p.speeds[2], 4.0);
  EXPECT_TRUE(p.bounds[kVarValveArea].free());
  EXPECT_FALSE(p.bounds[kVarHysteresis].free());
  EXPECT_DOUBLE_EQ(p.bounds[kVarHysteresis].min, 10.0);
  // Absent variables are fixed at the device tables' values (the paper's device).
  EXPECT_FALSE(p.bounds[kVarVolumeC0].free());
  EXPECT_DOUBLE_EQ(p.bounds[kVarVolumeC0].min, default_config().device.geometry.volume_C0);
  EXPECT_EQ(p.objective, Objective::kMinAbsorbed);
}

TEST(DesignProblem, DefaultRoundTripsThroughToml) {
  const DesignProblem d = default_design_problem();
  const DesignProblem p = parse_design_problem(design_problem_toml(d), "roundtrip.toml");
  EXPECT_EQ(p.speeds, d.speeds);
  EXPECT_EQ(p.mass, d.mass);
  EXPECT_EQ(p.stroke_limit, d.stroke_limit);
  EXPECT_EQ(p.deceleration_limit, d.deceleration_limit);
  EXPECT_EQ(p.pressure_limit, d.pressure_limit);
  EXPECT_EQ(p.max_valve_switches, d.max_valve_switches);
  EXPECT_EQ(p.rtol, d.rtol);
  EXPECT_EQ(p.safety_margin, d.safety_margin);
  for (int i = 0; i < kNumDesignVariables; ++i) {
    EXPECT_EQ(p.bounds[i].min, d.bounds[i].min) << design_variable_name(i);
    EXPECT_EQ(p.bounds[i].max, d.bounds[i].max) << design_variable_name(i);
  }
  EXPECT_EQ(to_toml(p.base), to_toml(d.base));
}

// A variable absent from [design] takes the device tables' value, and the written problem
// names it: that value must read back. Found by the fuzzer: a sealed gas spring
// ([device] valve_area = 0) was read, then refused as "[design] valve_area = 0: must be > 0".
TEST(DesignProblem, AnAbsentVariableWithAnEdgeValueRoundTrips) {
  std::string text = kSmallProblem;
  const std::string free_area = "valve_area = [0.5e-6, 40e-6]\n";
  text.erase(text.find(free_area), free_area.size());
  Config sealed = default_config();
  sealed.device.valve_area = 0.0;
  const std::string device = to_toml(sealed);
  text = device.substr(0, device.find("\n[test]")) + "\n" + text;
  const DesignProblem p = parse_design_problem(text, "sealed.toml");
  EXPECT_EQ(p.bounds[kVarValveArea].min, 0.0);
  EXPECT_FALSE(p.bounds[kVarValveArea].free());
  const std::string written = design_problem_toml(p);
  const DesignProblem back = parse_design_problem(written, "sealed-roundtrip.toml");
  EXPECT_EQ(back.bounds[kVarValveArea].min, 0.0);
  EXPECT_EQ(design_problem_toml(back), written);
}

// studies/optimize_default.toml is the built-in default written out
// (`paa optimize --write-problem studies/optimize_default.toml`).
TEST(DesignProblem, CommittedDefaultFileIsTheBuiltInDefault) {
  const std::string path = testing::source_dir() + "/studies/optimize_default.toml";
  const DesignProblem p = load_design_problem(path);
  const DesignProblem d = default_design_problem();
  EXPECT_EQ(p.speeds, d.speeds);
  EXPECT_EQ(p.deceleration_limit, d.deceleration_limit);
  for (int i = 0; i < kNumDesignVariables; ++i) {
    EXPECT_EQ(p.bounds[i].min, d.bounds[i].min) << design_variable_name(i);
    EXPECT_EQ(p.bounds[i].max, d.bounds[i].max) << design_variable_name(i);
  }
}

TEST(DesignProblem, DefaultMatchesTheIssue) {
  const DesignProblem d = default_design_problem();
  EXPECT_EQ(d.mass, 3.0);
  // Issue 12: goods of 2 to 4 kg at 1 to 3 m/s (5 m/s is out of reach for that mass range at
  // 15 g within 90 mm), the controller as built, the device's tolerances.
  ASSERT_EQ(d.speeds.size(), 5u);
  EXPECT_EQ(d.speeds.front(), 1.0);
  EXPECT_EQ(d.speeds.back(), 3.0);
  EXPECT_EQ(d.mass_range(), (std::pair<double, double>{2.0, 4.0}));
  EXPECT_EQ(d.uncertainty.size(), 6u);
  EXPECT_EQ(d.base.controller.sample_period, 1e-3);
  EXPECT_EQ(d.base.controller.delay, 1e-3);
  EXPECT_EQ(d.deceleration_limit, 15 * 9.80665);
  // The two-level bound of the default's comment: 4.2 m/s.
  const double a = d.deceleration_limit, s = d.stroke_limit;
  EXPECT_NEAR(std::sqrt(4.0 * a * s / (4.0 - 2.0 / 2)), 4.2, 0.01);
  // No chamber empties: V_C0 - A1 s > 0 at the lower bound.
  const Geometry& g = d.base.device.geometry;
  EXPECT_GT(d.bounds[kVarVolumeC0].min - g.piston_area * g.stroke, 0.0);
  EXPECT_TRUE(infeasibility_reasons(d).empty());
}

struct BadCase {
  std::string text;
  std::vector<std::string> expected;  // substrings of the message
};

TEST(DesignProblem, BadFilesGetStrictErrors) {
  const std::string base = kSmallProblem;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = base;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  const std::vector<BadCase> cases = {
      {base + "colour = 1\n", {"bad.toml", "[design] colour", "unknown key"}},
      {with("mass = 3.0", "mass = 3.0\nweight = 2"),
       {"bad.toml", "[problem] weight", "unknown key"}},
      {with("mass = 3.0", "mass = \"heavy\""), {"[problem] mass", "must be a number", "a string"}},
      {with("mass = 3.0", "mass = -3.0"), {"[problem] mass", "must be >= 0.001 kg"}},
      {with("mass = 3.0\n", ""), {"[problem] mass", "missing"}},
      {with("valve_area = [0.5e-6, 40e-6]", "valve_area = [40e-6, 0.5e-6]"),
       {"[design] valve_area", "min must be <= max"}},
      {with("valve_area = [0.5e-6, 40e-6]", "valve_area = [-1e-6, 40e-6]"),
       {"[design] valve_area", "min = -1e-06", "must be >= 0"}},
      {with("valve_area = [0.5e-6, 40e-6]", "valve_area = [1e-6, 2e-6, 3e-6]"),
       {"[design] valve_area", "[min, max]"}},
      {with("valve_area = [0.5e-6, 40e-6]", "valve_area = \"big\""),
       {"[design] valve_area", "must be a number"}},
      {with("hysteresis = 10", "hysteresis = 0"), {"[design] hysteresis", "must be > 0"}},
      {with("speeds = 3", "speeds = 0"), {"[problem] speeds", "[1, 1000]"}},
      {with("speed_max = 4.0", "speed_max = 1.0"), {"[problem] speed_max", "speed_min"}},
      {with("speed_min = 2.0\nspeed_max = 4.0\nspeeds = 3", "speeds = [2.0, 1.0]"),
       {"[problem] speeds[1]", "strictly increasing"}},
      {with("stroke_limit = 0.09", "stroke_limit = 0.2"),
       {"[problem] stroke_limit", "[device] stroke"}},
      {with("pressure_limit = 3e6", "pressure_limit = 3e6\nobjective = \"best\""),
       {"[problem] objective", "min_absorbed"}},
      {with("[design]", "[design]\nvolume_C0 = [5e-5, 2e-4]"),
       {"[design] volume_C0", "chamber C would empty"}},
      {base + "[test]\ndrive = \"impact\"\nmass = 1\nspeed = 1\n", {"[test]", "not allowed"}},
      {base + "[pump]\nx = 1\n", {"bad.toml", "[pump]", "unknown table"}},
      // The device tables keep core/config.h's rules and messages.
      {base + "[ambient]\npressure = -1\ntemperature = 292\n",
       {"[ambient] pressure", "must be >= 1000 Pa"}},
      {"[problem\nmass = 1", {"bad.toml", "TOML syntax error"}},
      {"[design]\nforce_ref = 1\n", {"[problem]", "missing table"}},
  };
  for (const BadCase& c : cases) {
    const std::string message = error_of(c.text);
    ASSERT_FALSE(message.empty()) << "accepted:\n" << c.text;
    for (const std::string& e : c.expected) {
      EXPECT_NE(message.find(e), std::string::npos) << "message: " << message << "\nwants: " << e;
    }
  }
}

TEST(DesignProblem, ADecelerationLimitBelowTheIdealForceIsInfeasible) {
  DesignProblem p = default_design_problem();
  p.speeds = {1.0, 3.0, 5.0};
  const double ideal = 5.0 * 5.0 / (2 * 0.09);  // [m/s^2] v^2 / (2 s) = 138.9
  p.deceleration_limit = 0.9 * ideal;
  const std::vector<std::string> r = infeasibility_reasons(p);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NE(r[0].find("deceleration_limit"), std::string::npos) << r[0];
  EXPECT_NE(r[0].find("138.889"), std::string::npos) << r[0];
  EXPECT_NE(r[0].find("11.11 % more"), std::string::npos) << r[0];  // 1/0.9 - 1
  p.deceleration_limit = 1.001 * ideal;
  EXPECT_TRUE(infeasibility_reasons(p).empty());
}

TEST(DesignEvaluator, FailedRunsAreInfeasibleAndCounted) {
  DesignProblem p = default_design_problem();
  p.base.controller.sample_period = p.base.controller.delay = 0.0;  // the ideal relay chatters
  p.speeds = {5.0};
  p.max_valve_switches = 1;  // the simulation stops past switch_cap() = 12 switches
  ASSERT_EQ(p.switch_cap(), 12);
  DesignEvaluator ev(p, 1);
  // A hardware that switches at 5 m/s (the adaptive design of the default problem, rounded).
  const DesignPoint x = {9.0e-5, 3.2e-6, 0.98e6, 19e-6, 400.0, 17.0};
  const SpeedEvaluation e = ev.evaluate_speed(x, 5.0);
  EXPECT_EQ(e.status, Status::kTooManySwitches);
  EXPECT_FALSE(e.feasible);
  EXPECT_EQ(e.margin_stroke, -1.0);
  EXPECT_GT(e.violation(), 0.0);
  EXPECT_EQ(ev.counters().too_many_switches.load(), 1);
  EXPECT_EQ(ev.counters().failures.load(), 1);
  const DesignEvaluation d = ev.evaluate_fixed(x);
  EXPECT_FALSE(d.feasible);
  EXPECT_TRUE(std::isfinite(d.objective));
  EXPECT_EQ(d.objective, 0.0);  // a failed run absorbs nothing in the objective
}

// The switch limit is a constraint like the others (a margin, a violation with a slope), not
// only the simulation's cap.
TEST(DesignEvaluator, SwitchLimitIsAConstraint) {
  DesignProblem p = default_design_problem();
  p.speeds = {5.0};
  const DesignPoint x = {9.0e-5, 3.2e-6, 0.98e6, 19e-6, 400.0, 17.0};
  const SpeedEvaluation free_run = DesignEvaluator(p, 1).evaluate_speed(x, 5.0);
  ASSERT_EQ(free_run.status, Status::kOk);
  const long n = free_run.valve_switches;
  ASSERT_GE(n, 4);
  p.max_valve_switches = n;  // exactly at the limit: the margin is 0, the limit kept
  const SpeedEvaluation at = DesignEvaluator(p, 1).evaluate_speed(x, 5.0);
  EXPECT_EQ(at.margin_switches, 0.0);
  EXPECT_EQ(at.feasible, free_run.feasible);
  p.max_valve_switches = n - 2;  // two over: the run completes, the design is infeasible
  const SpeedEvaluation over = DesignEvaluator(p, 1).evaluate_speed(x, 5.0);
  EXPECT_EQ(over.status, Status::kOk);
  EXPECT_EQ(over.valve_switches, n);
  EXPECT_FALSE(over.feasible);
  EXPECT_DOUBLE_EQ(over.margin_switches, -2.0 / (n - 2));
  EXPECT_GE(over.violation(), 2.0 / (n - 2));
}

TEST(DesignEvaluator, MarginsMatchTheFigures) {
  DesignProblem p = default_design_problem();
  DesignEvaluator ev(p, 2);
  const DesignPoint x = {9.0e-5, 3.2e-6, 0.98e6, 19e-6, 400.0, 17.0};
  const DesignEvaluation d = ev.evaluate_fixed(x);
  ASSERT_EQ(d.speeds.size(), p.speeds.size());
  double min_absorbed = 1.0;
  for (const SpeedEvaluation& e : d.speeds) {
    ASSERT_EQ(e.status, Status::kOk);
    EXPECT_NEAR(e.margin_stroke, 1.0 - e.figures.stroke_used.value() / 0.09, 1e-12);
    EXPECT_NEAR(e.margin_deceleration, 1.0 - e.figures.peak_deceleration.value() / (15 * 9.80665),
                1e-12);
    EXPECT_NEAR(e.margin_pressure, 1.0 - e.figures.peak_pressure.value() / 3e6, 1e-12);
    min_absorbed = std::min(min_absorbed, e.figures.absorbed_fraction.value());
  }
  EXPECT_EQ(d.objective, min_absorbed);
  // The same design single-threaded gives the same numbers (each simulate() owns its state).
  DesignEvaluator serial(p, 1);
  const DesignEvaluation s = serial.evaluate_fixed(x);
  for (size_t i = 0; i < d.speeds.size(); ++i) {
    EXPECT_EQ(s.speeds[i].figures.absorbed_fraction.value(),
              d.speeds[i].figures.absorbed_fraction.value());
  }
}

// The inner search never does worse than any threshold of a plain uniform scan (it contains
// one), and keeps the limits when a feasible threshold exists.
TEST(DesignEvaluator, InnerSearchBeatsAPlainScan) {
  DesignProblem p = default_design_problem();
  // The ideal relay: this hardware keeps every limit at 4 m/s with it.
  p.base.controller.sample_period = p.base.controller.delay = 0.0;
  DesignEvaluator ev(p, 1);
  const DesignPoint x = {9.0e-5, 3.2e-6, 0.98e6, 19e-6, 0.0, 17.0};
  const SpeedEvaluation best = ev.best_force_ref(x, 4.0);
  ASSERT_TRUE(best.feasible);
  double scan_best = -1.0;
  for (int k = 0; k < 24; ++k) {
    DesignPoint xi = x;
    xi[kVarForceRef] = 20.0 + (1500.0 - 20.0) * k / 23.0;
    const SpeedEvaluation e = ev.evaluate_speed(xi, 4.0);
    if (e.feasible) scan_best = std::max(scan_best, e.figures.absorbed_fraction.value());
  }
  EXPECT_GE(best.figures.absorbed_fraction.value(), scan_best);
  EXPECT_GE(best.force_ref, 20.0);
  EXPECT_LE(best.force_ref, 1500.0);
}

TEST(WorkerPool, RunsEveryIndexOnce) {
  WorkerPool pool(2);
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> hits(37);
    pool.parallel_for(37, [&](int i) { hits[i]++; });
    for (auto& h : hits) ASSERT_EQ(h.load(), 1);
  }
}

}  // namespace
}  // namespace paa

namespace paa {
namespace {

// The three objectives from per-speed results.
TEST(DesignEvaluator, ObjectivesAggregateTheSpeeds) {
  DesignProblem p = default_design_problem();
  p.speeds = {1.0, 2.0, 3.0};
  auto make = [](double v, bool feasible, double absorbed) {
    SpeedEvaluation e;
    e.speed = v;
    e.feasible = feasible;
    e.figures.absorbed_fraction = absorbed;
    // The margins below stand for figures that are defined (their values do not matter here).
    e.figures.stroke_used = e.figures.peak_deceleration = e.figures.peak_pressure = 1.0;
    e.margin_stroke = e.margin_pressure = e.margin_switches = 0.5;
    e.margin_deceleration = feasible ? 0.5 : -0.2;  // violation 0.2 when infeasible
    return e;
  };
  DesignEvaluation ev;
  ev.speeds = {make(1.0, true, 0.9), make(2.0, true, 0.6), make(3.0, false, 0.8)};
  p.objective = Objective::kMinAbsorbed;
  DesignEvaluator(p, 1).aggregate(&ev);
  EXPECT_DOUBLE_EQ(ev.objective, 0.6);
  EXPECT_DOUBLE_EQ(ev.violation, 0.2);
  EXPECT_FALSE(ev.feasible);
  p.objective = Objective::kMeanAbsorbed;
  DesignEvaluator(p, 1).aggregate(&ev);
  EXPECT_DOUBLE_EQ(ev.objective, (0.9 + 0.6 + 0.8) / 3);
  p.objective = Objective::kMaxSpeed;
  DesignEvaluator(p, 1).aggregate(&ev);
  // 2 m/s stopped within every limit, 3 m/s not: 2 + 0.5 (3 - 2) / (1 + 0.2).
  EXPECT_DOUBLE_EQ(ev.objective, 2.0 + 0.5 / 1.2);
  EXPECT_TRUE(ev.feasible);  // no constraint in this objective
  ev.speeds[2] = make(3.0, true, 0.8);
  DesignEvaluator(p, 1).aggregate(&ev);
  EXPECT_DOUBLE_EQ(ev.objective, 3.0);
}

}  // namespace
// Every design variable is a registry key (core/parameters.h) with the registry's unit.
TEST(DesignVariables, EachNamesARegistryKeyWithItsUnit) {
  for (int i = 0; i < kNumDesignVariables; ++i) {
    const ParameterSpec* spec = find_parameter(design_variable_key(i));
    ASSERT_NE(spec, nullptr) << design_variable_key(i);
    EXPECT_EQ(spec->unit, design_variable_unit(i)) << design_variable_key(i);
    // One name table, both ways.
    EXPECT_EQ(kDesignVariableNames.find(design_variable_name(i)), static_cast<DesignVariable>(i));
  }
  // A design point sets each variable's registry key on the device tables, and an absent
  // [design] variable is fixed at that key's value there.
  const DesignProblem p = parse_design_problem(kSmallProblem, "small.toml");
  DesignPoint x{};
  for (int i = 0; i < kNumDesignVariables; ++i) {
    const ParameterSpec* spec = find_parameter(design_variable_key(i));
    x[static_cast<size_t>(i)] = 1.5 * spec->get(p.base) + 1e-3;
    if (!p.bounds[i].free()) EXPECT_EQ(p.bounds[i].min, spec->get(p.base)) << spec->key;
  }
  const Config c = design_config(p, x, 2.0);
  for (int i = 0; i < kNumDesignVariables; ++i)
    EXPECT_EQ(find_parameter(design_variable_key(i))->get(c), x[static_cast<size_t>(i)])
        << design_variable_key(i);
  EXPECT_EQ(c.initial.pressure_D, x[kVarInitialPressure]);  // both chambers
  // The unknown-key message lists the table.
  EXPECT_NE(error_of(std::string(kSmallProblem) + "volume_X = 1\n")
                .find("unknown key (allowed: volume_C0, volume_D0, initial_pressure, valve_area, "
                      "force_ref, hysteresis)"),
            std::string::npos)
      << error_of(std::string(kSmallProblem) + "volume_X = 1\n");
}

}  // namespace paa
