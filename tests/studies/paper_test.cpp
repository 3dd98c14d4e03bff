// paper_test.cpp: the paper reproduction (studies/paper.h). The test definitions follow
// MODEL.md 7 (amplitude and speed kept, f = v / (2 pi a)); a regression test recomputes three
// cheap tests and compares their key figures with the committed results/paper/figures.json.
#include "studies/paper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/text.h"
#include "tests/reference_problems.h"
#include "tests/test_support.h"

namespace paa {
namespace {

// Relative tolerance of the regression against the committed figures: the fast path is
// deterministic, so only a change of the model, the integrator or the compiler's arithmetic
// moves them; 1e-6 is the agreement of the fast path with CVODE at rtol 1e-9 (figures.md).
constexpr double kRegressionTol = 1e-6;

const PaperTest& find_test(const std::vector<PaperTest>& tests, const std::string& name) {
  for (const PaperTest& t : tests)
    if (t.name == name) return t;
  throw std::runtime_error("no paper test " + name);
}

TEST(PaperTests, FollowModelSection7AndTheIssue) {
  const std::vector<PaperTest> tests = paper_tests();
  ASSERT_EQ(tests.size(), 15u);  // 3 (Fig 9) + 2 (Fig 10) + 5 (Fig 11) + 5 (Fig 12)
  for (const PaperTest& t : tests) {
    EXPECT_EQ(t.amplitude, 0.04) << t.name;
    EXPECT_EQ(t.cycles, 2) << t.name;
    EXPECT_EQ(t.hysteresis, 10.0) << t.name;
  }
  // Sine frequency f = v / (2 pi a): about 1 Hz and 2 Hz, peak speed 2 pi f a = v.
  const PaperTest& slow = find_test(tests, "fig10_sine_v0.25");
  EXPECT_NEAR(slow.frequency(), 0.9947, 1e-4);
  EXPECT_NEAR(2 * M_PI * slow.frequency() * slow.amplitude, 0.25, 1e-15);
  EXPECT_NEAR(find_test(tests, "fig9_energy").frequency(), 1.9894, 1e-4);
  // Figure 9: n = 1 and n = kappa' = 1 + R/c_v against the energy model.
  EXPECT_EQ(find_test(tests, "fig9_polytropic_n1").gas_model, GasModel::kPolytropic);
  EXPECT_EQ(find_test(tests, "fig9_polytropic_n1").polytropic_exponent, 1.0);
  EXPECT_NEAR(find_test(tests, "fig9_polytropic_kappa").polytropic_exponent, 1.39946, 1e-5);
  // Figures 11 and 12: triangle 0.25 m/s, p_init 0.3 / 0.5 MPa, CTRL 100 to 500 N.
  const PaperTest& t11 = find_test(tests, "fig11_ctrl400");
  EXPECT_EQ(t11.drive, DriveKind::kTriangle);
  EXPECT_EQ(t11.p_init, 0.3e6);
  EXPECT_EQ(t11.force_ref, 400.0);
  EXPECT_EQ(find_test(tests, "fig12_ctrl100").p_init, 0.5e6);

  // The scenario of fig9_energy is the shared reference sine of the tests.
  const Scenario s = paper_scenario(find_test(tests, "fig9_energy"));
  const Scenario ref = testing::reference_sine();
  EXPECT_EQ(s.drive.kind, ref.drive.kind);
  EXPECT_DOUBLE_EQ(s.drive.sine.frequency, ref.drive.sine.frequency);
  EXPECT_EQ(s.controller.force_ref, ref.controller.force_ref);
  EXPECT_EQ(s.initial.pressure_C, ref.initial.pressure_C);
}

TEST(PaperTests, MaxRelativeDifferenceFindsTheWorstFigure) {
  SimulationResult a, b;
  a.kinematic_figures.peak_force = 100.0;
  a.kinematic_figures.min_force = -100.0;
  a.kinematic_figures.peak_pressure_C = 1e6;
  a.kinematic_figures.peak_pressure_D = 2e6;
  a.kinematic_figures.energy_per_cycle = {10.0, 20.0};
  a.kinematic_figures.cycles = 2;
  b = a;
  b.kinematic_figures.energy_per_cycle[1] = 20.2;  // 0.99 % off
  std::string worst;
  EXPECT_NEAR(max_relative_difference(a, b, &worst), 0.2 / 20.2, 1e-15);
  EXPECT_EQ(worst, "energy_cycle_2");
  b.status = Status::kIntegratorFailure;
  EXPECT_TRUE(std::isinf(max_relative_difference(a, b)));
}

// The committed results/paper/figures.json, recomputed for three cheap tests.
TEST(PaperTests, StatementsSetWhatThePaperStatesBesideWhatWeRanAndClaimNoCurveValues) {
  // MODEL.md 7: the paper's 10 and 20 Hz beside the frequencies run (amplitude and speed kept).
  const std::vector<PaperStatement> lines = paper_statements();
  ASSERT_FALSE(lines.empty());
  bool drive = false, curves = false;
  for (const PaperStatement& p : lines) {
    EXPECT_FALSE(p.paper.empty() || p.ours.empty() || p.why.empty()) << p.quantity;
    if (p.quantity == "sine drive") {
      drive = true;
      EXPECT_NE(p.paper.find("10 Hz and 20 Hz"), std::string::npos) << p.paper;
      EXPECT_NE(p.ours.find(table_number(PaperTest{.speed = 0.5}.frequency())), std::string::npos)
          << p.ours;
    }
    // The paper's plotted values are not in the project's sources: said, and no number given.
    if (p.quantity == "measured and modelled curves") {
      curves = true;
      EXPECT_NE(p.why.find("not in the project's sources"), std::string::npos) << p.why;
    }
  }
  EXPECT_TRUE(drive);
  EXPECT_TRUE(curves);
}

TEST(PaperRegression, KeyFiguresMatchTheCommittedResults) {
  const std::string path = testing::source_dir() + "/results/paper/figures.json";
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": run `paa paper --out results/paper`";
  const nlohmann::json committed = nlohmann::json::parse(testing::read_text(path));
  const double rtol = committed.at("rtol").get<double>();
  EXPECT_EQ(rtol, 1e-9);
  EXPECT_LE(committed.at("max_relative_difference_fast_vs_cvode").get<double>(), 1e-5);
  const std::vector<PaperTest> tests = paper_tests();
  ASSERT_EQ(committed.at("tests").size(), tests.size());

  int compared = 0;
  for (const char* name : {"fig9_polytropic_n1", "fig9_polytropic_kappa", "fig11_ctrl500"}) {
    const PaperTest& test = find_test(tests, name);
    const nlohmann::json* row = nullptr;
    for (const nlohmann::json& r : committed.at("tests"))
      if (r.at("name") == name) row = &r;
    ASSERT_NE(row, nullptr) << name;
    const nlohmann::json& fast = row->at("fast");
    // "completed" (core/figures.h outcome names); "ok" in results written before them.
    const std::string status = fast.at("status").get<std::string>();
    ASSERT_TRUE(status == "completed" || status == "ok") << name << ": " << status;

    const SimulationResult r = run_paper_test(test, IntegratorKind::kFast, rtol);
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    const KinematicFigures& k = r.kinematic_figures;
    auto expect_rel = [&](const char* key, double value) {
      const double ref = fast.at(key).get<double>();
      EXPECT_NEAR(value, ref, kRegressionTol * std::abs(ref)) << name << " " << key;
    };
    expect_rel("peak_force", k.peak_force.value());
    expect_rel("min_force", k.min_force.value());
    expect_rel("peak_pressure_C", k.peak_pressure_C.value());
    expect_rel("peak_pressure_D", k.peak_pressure_D.value());
    const nlohmann::json& energy = fast.at("energy_per_cycle");
    ASSERT_EQ(energy.size(), k.energy_per_cycle.size()) << name;
    for (size_t i = 0; i < energy.size(); ++i)
      EXPECT_NEAR(k.energy_per_cycle[i], energy[i].get<double>(),
                  kRegressionTol * std::abs(energy[i].get<double>()))
          << name << " cycle " << i + 1;
    EXPECT_EQ(r.valve_switches, fast.at("valve_switches").get<long>()) << name;
    ++compared;
  }
  EXPECT_EQ(compared, 3);
}

// The job gives every test as values (no file): the fast runs with their trajectory, the
// cross-check only when asked, the exit code from the statuses; a bad spec is refused.
TEST(PaperJob, RunsEveryTestAsValuesWithoutTheCrossCheckWhenNotAsked) {
  PaperSpec spec;
  spec.cross_check = false;
  spec.points = 50;
  const PaperResult r = run_paper(spec);
  ASSERT_EQ(r.outcomes.size(), paper_tests().size());
  for (const PaperOutcome& o : r.outcomes) {
    EXPECT_TRUE(o.fast.ok()) << o.test.name;
    EXPECT_GE(o.trajectory.samples.size(), 50u) << o.test.name;
    EXPECT_EQ(o.cvode.stats.steps, 0) << o.test.name;  // not run
  }
  EXPECT_EQ(r.worst_where, "-");
  EXPECT_EQ(paper_exit_code(r), 0);
  spec.rtol = 1.0;
  EXPECT_THROW(run_paper(spec), std::invalid_argument);
  spec.rtol = 1e-9;
  spec.points = 0;
  EXPECT_THROW(check_paper_spec(spec), std::invalid_argument);
}

}  // namespace
}  // namespace paa
