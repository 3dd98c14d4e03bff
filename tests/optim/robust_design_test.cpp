// Tests of optim/robust_design.h and the [uncertainty] reading of optim/design_problem.h: the
// worst case of a mass-only problem against a brute-force grid, the working-set envelope, the
// Clopper-Pearson bound against its definition, the seeded sampling, the strict reader.
#include "optim/robust_design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace paa {
namespace {

// The default problem's hardware near its robust fixed optimum (rounded), mass-only
// uncertainty: M uniform on [2, 4] kg, two speeds.
DesignProblem mass_only_problem() {
  DesignProblem p = default_design_problem();
  p.speeds = {2.0, 3.0};
  p.uncertainty.clear();
  UncertainParameter m;
  m.key = "problem.mass";
  m.min = 2.0;
  m.max = 4.0;
  p.uncertainty.push_back(m);
  p.mass = 3.0;
  return p;
}
const DesignPoint kDesign = {2.4e-4, 1.2e-5, 0.45e6, 6e-6, 200.0, 20.0};

// Heavier goods travel further, lighter ones decelerate harder: at each speed the worst stroke
// margin is the heaviest body's and the worst deceleration margin the lightest's, as a
// 41-point grid over the mass finds them; the search returns those cases and margins.
TEST(WorstCase, MassOnlyMatchesABruteForceGrid) {
  const DesignProblem p = mass_only_problem();
  DesignEvaluator ev(p, 1, IntegratorKind::kFast);
  const std::vector<double> refs(p.speeds.size(), kDesign[kVarForceRef]);
  const WorstCaseSearch s = find_worst_cases(ev, kDesign, refs, 2);
  ASSERT_EQ(s.speeds.size(), 2u);
  EXPECT_EQ(s.corners, 2);
  for (size_t i = 0; i < p.speeds.size(); ++i) {
    std::array<double, kNumWorstKinds> grid_min;
    std::array<double, kNumWorstKinds> grid_arg;
    grid_min.fill(1e300);
    for (int k = 0; k <= 40; ++k) {
      UncertainCase c{{2.0 + 2.0 * k / 40.0}};
      const SpeedEvaluation e = ev.evaluate_case(kDesign, p.speeds[i], &c);
      ASSERT_EQ(e.status, Status::kOk);
      for (int kind = 0; kind < kNumWorstKinds; ++kind) {
        if (worst_value(e, kind) < grid_min[kind]) {
          grid_min[kind] = worst_value(e, kind);
          grid_arg[kind] = c.values[0];
        }
      }
    }
    // The physics the test rests on (else it would pass vacuously at the centre).
    ASSERT_EQ(grid_arg[kWorstStroke], 4.0) << "v = " << p.speeds[i];
    ASSERT_EQ(grid_arg[kWorstDeceleration], 2.0) << "v = " << p.speeds[i];
    for (int kind = 0; kind < kNumWorstKinds; ++kind) {
      const WorstCase& w = s.speeds[i].worst[kind];
      if (grid_arg[kind] == 2.0 || grid_arg[kind] == 4.0) {
        // A minimum at an end of the range (stroke, deceleration): the search's corner, the
        // same simulation, so exactly the grid's case and margin.
        EXPECT_EQ(w.c.values[0], grid_arg[kind]) << worst_kind_name(kind);
        EXPECT_EQ(w.value, grid_min[kind]) << worst_kind_name(kind);
      } else {
        // An interior minimum (the sampled relay makes the pressure and the absorbed fraction a
        // sawtooth in the mass): the line search's 6 points and golden section get within
        // 0.005 of the 41-point grid (measured 2e-4 and 1.6e-3); a local search, said so.
        constexpr double kInteriorTol = 5e-3;
        EXPECT_NEAR(w.value, grid_min[kind], kInteriorTol) << worst_kind_name(kind);
      }
    }
  }
  // The envelope over a working set of both ends is the brute-force worst case.
  DesignProblem q = p;
  q.cases = choose_working_set(q, {&s});
  EXPECT_EQ(q.cases.back().values, centre_case(q).values);  // the centre last
  DesignEvaluator envelope(q, 1, IntegratorKind::kFast);
  for (size_t i = 0; i < p.speeds.size(); ++i) {
    const SpeedEvaluation e = envelope.evaluate_speed(kDesign, p.speeds[i]);
    if (!e.feasible) continue;  // stops at the first infeasible case (a lower bound)
    EXPECT_EQ(e.margin_stroke, s.speeds[i].worst[kWorstStroke].value);
    EXPECT_EQ(e.margin_deceleration, s.speeds[i].worst[kWorstDeceleration].value);
    EXPECT_EQ(e.figures.absorbed_fraction.value(), s.speeds[i].worst[kWorstAbsorbed].value);
  }
}

// The bound is the p at which the binomial cdf of the observed count is 1 - confidence.
TEST(ClopperPearson, MeetsItsDefinition) {
  // No failures: the closed form 1 - alpha^(1/n).
  EXPECT_NEAR(clopper_pearson_upper(0, 200), 1.0 - std::pow(0.05, 1.0 / 200), 1e-10);
  EXPECT_EQ(clopper_pearson_upper(7, 7), 1.0);
  double previous = 0.0;
  for (long k : {0L, 1L, 5L, 20L, 100L}) {
    const long n = 200;
    const double p = clopper_pearson_upper(k, n);
    EXPECT_GT(p, static_cast<double>(k) / n);
    EXPECT_GT(p, previous);
    previous = p;
    double cdf = 0.0;  // direct summation of the binomial terms
    for (long i = 0; i <= k; ++i) {
      cdf += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) +
                      i * std::log(p) + (n - i) * std::log1p(-p));
    }
    EXPECT_NEAR(cdf, 0.05, 1e-9) << "k = " << k;
  }
}

// Samples: the same seed gives the same counts; the counts are consistent.
TEST(SampleDesign, SeededAndConsistent) {
  const DesignProblem p = mass_only_problem();
  DesignEvaluator ev(p, 1, IntegratorKind::kFast);
  const std::vector<double> refs(p.speeds.size(), kDesign[kVarForceRef]);
  const SampleCheck a = sample_design(ev, kDesign, refs, 40, 7, 2);
  const SampleCheck b = sample_design(ev, kDesign, refs, 40, 7, 1);
  EXPECT_EQ(a.breaks, b.breaks);
  EXPECT_EQ(a.mean_absorbed, b.mean_absorbed);
  EXPECT_EQ(a.runs, 80);
  for (int k = 0; k < 4; ++k) {
    EXPECT_LE(a.breaks[k], a.any);
    EXPECT_DOUBLE_EQ(a.upper[k], clopper_pearson_upper(a.breaks[k], 40));
  }
  EXPECT_LE(a.min_absorbed, a.mean_absorbed);
}

// [uncertainty] and [problem] mass = [min, max]: every form read, written back, read again.
TEST(Uncertainty, ReadsEveryFormAndRoundTrips) {
  const std::string text = design_problem_toml(default_design_problem()) +
                           "";  // the default has a mass range and relative tolerances
  const DesignProblem d = parse_design_problem(text, "default.toml");
  ASSERT_EQ(d.uncertainty.size(), 6u);
  EXPECT_EQ(d.uncertainty[0].key, "problem.mass");
  EXPECT_EQ(d.mass, 3.0);
  EXPECT_EQ(d.mass_range(), (std::pair<double, double>{2.0, 4.0}));
  // The file's order is the built-in one (parameters in key order after the mass).
  const DesignProblem builtin = default_design_problem();
  for (size_t i = 0; i < d.uncertainty.size(); ++i) {
    EXPECT_EQ(d.uncertainty[i].key, builtin.uncertainty[i].key);
    EXPECT_EQ(d.uncertainty[i].relative, builtin.uncertainty[i].relative);
    EXPECT_EQ(d.uncertainty[i].min, builtin.uncertainty[i].min);
    EXPECT_EQ(d.uncertainty[i].max, builtin.uncertainty[i].max);
  }
  EXPECT_EQ(d.uncertainty[1].key, "controller.speed_error");
  EXPECT_EQ(d.uncertainty[3].key, "device.friction");
  EXPECT_DOUBLE_EQ(d.uncertainty[3].max, 0.3);
  std::string normal = text;
  normal.replace(normal.find("device.friction = { relative = [-0.3, 0.3] }"),
                 std::string("device.friction = { relative = [-0.3, 0.3] }").size(),
                 "device.friction = { sigma = 2.0, truncation = 3 }");
  const DesignProblem n = parse_design_problem(normal, "normal.toml");
  EXPECT_EQ(n.uncertainty[3].distribution, Distribution::kNormal);
  EXPECT_DOUBLE_EQ(n.uncertainty[3].mean, 15.0);  // the device's friction
  EXPECT_DOUBLE_EQ(n.uncertainty[3].min, 9.0);
  EXPECT_DOUBLE_EQ(n.uncertainty[3].max, 21.0);
  const DesignProblem again = parse_design_problem(design_problem_toml(n), "again.toml");
  EXPECT_EQ(again.uncertainty[3].min, n.uncertainty[3].min);
  EXPECT_EQ(again.uncertainty[3].sigma, 2.0);
  // apply_case: relative on the design's value, absolute mass on the drive.
  Config c = design_config(d, initial_point(d), 2.0);
  const double p0 = c.initial.pressure_C;
  ASSERT_EQ(d.uncertainty[5].key, "initial.pressure");
  apply_case(d.uncertainty, UncertainCase{{4.0, 0.01, 0.0, 0.0, 0.0, 0.05}}, &c);
  EXPECT_EQ(c.controller.speed_error, 0.01);
  EXPECT_EQ(c.drive.impact.mass, 4.0);
  EXPECT_DOUBLE_EQ(c.initial.pressure_C, 1.05 * p0);
  EXPECT_DOUBLE_EQ(c.initial.pressure_D, 1.05 * p0);
}

TEST(Uncertainty, BadEntriesGetStrictErrors) {
  const std::string base = design_problem_toml(default_design_problem());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = base;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  auto error_of = [](const std::string& text) -> std::string {
    try {
      parse_design_problem(text, "bad.toml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string fr = "device.friction = { relative = [-0.3, 0.3] }";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {with(fr, "device.colour = [1, 2]"), {"bad.toml", "uncertainty", "colour", "unknown"}},
      {with(fr, "device.friction = [20, 10]"), {"[uncertainty] device.friction", "min < max"}},
      {with(fr, "device.friction = [-5, 10]"), {"device.friction", "-5"}},
      {with(fr, "device.friction = { relative = [-1.5, 0.3] }"), {"device.friction", "(-1, 10]"}},
      {with(fr, "device.friction = { sigma = 2, truncation = 9 }"), {"truncation", "(0, 6]"}},
      {with(fr, "device.friction = { sigma = -2, truncation = 3 }"), {"sigma", "must be > 0"}},
      {with(fr, "device.friction = { spread = 2 }"), {"spread", "unknown key"}},
      {with(fr, "device.friction = \"a lot\""), {"device.friction", "[min, max] or an inline"}},
      {with(fr, "device.valve_area = [1e-6, 2e-6]"), {"device.valve_area", "design variable"}},
      {with("mass = [2.0, 4.0]", "mass = [4.0, 2.0]"), {"[problem] mass", "min < max"}},
      {with("mass = [2.0, 4.0]", "mass = [2.0, 4.0, 5.0]"), {"[problem] mass", "[min, max]"}},
      {with(fr, "problem.mass = [2.0, 3.0]"), {"problem.mass", "uncertain twice"}},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = error_of(text);
    ASSERT_FALSE(message.empty()) << expected.front();
    for (const std::string& e : expected) {
      EXPECT_NE(message.find(e), std::string::npos) << "'" << e << "' not in: " << message;
    }
  }
}

}  // namespace
}  // namespace paa
