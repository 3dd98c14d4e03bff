// schedule_test.cpp: the adaptive schedule of the controller (issue 12): F_ref read at the
// measured impact speed (linear, clamped), [controller.force_ref_schedule] read and written
// exactly, strict errors, and an impact with a schedule is the impact with the scheduled
// threshold, on both integration paths.
#include <gtest/gtest.h>

#include <string>

#include "core/config.h"
#include "core/relay_controller.h"
#include "core/scenario.h"
#include "core/simulate.h"
#include "tests/reference_problems.h"

namespace paa {
namespace {

Controller scheduled() {
  Controller c;
  c.force_ref = 999.0;  // unused with a schedule
  c.schedule_speed = {1.0, 2.0, 4.0};
  c.schedule_force_ref = {300.0, 500.0, 400.0};
  return c;
}

TEST(Schedule, InterpolatesLinearlyAndClamps) {
  Controller c = scheduled();
  EXPECT_EQ(scheduled_force_ref(c, 0.5), 300.0);  // clamped below
  EXPECT_EQ(scheduled_force_ref(c, 1.0), 300.0);
  EXPECT_DOUBLE_EQ(scheduled_force_ref(c, 1.5), 400.0);
  EXPECT_EQ(scheduled_force_ref(c, 2.0), 500.0);
  EXPECT_DOUBLE_EQ(scheduled_force_ref(c, 3.0), 450.0);
  EXPECT_EQ(scheduled_force_ref(c, 9.0), 400.0);  // clamped above
  c.speed_error = 0.5;                            // the controller measures 1.5 v
  EXPECT_DOUBLE_EQ(scheduled_force_ref(c, 1.0), 400.0);
  c.schedule_speed.clear();
  c.schedule_force_ref.clear();
  EXPECT_EQ(scheduled_force_ref(c, 1.0), 999.0);  // no schedule: force_ref
}

TEST(Schedule, ReadAndWrittenExactly) {
  Config c = default_config();
  c.controller.schedule_speed = {1.0, 1.5, 3.25};
  c.controller.schedule_force_ref = {22.097050654551882, 23.3, 28.348904307360918};
  c.controller.speed_error = 0.02;
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("[controller.force_ref_schedule]"), std::string::npos) << text;
  const Config back = parse_config(text, "s.toml");
  EXPECT_EQ(back.controller.schedule_speed, c.controller.schedule_speed);
  EXPECT_EQ(back.controller.schedule_force_ref, c.controller.schedule_force_ref);
  EXPECT_EQ(back.controller.speed_error, 0.02);
  EXPECT_EQ(to_toml(back), text);
}

TEST(Schedule, BadTablesGetStrictErrors) {
  const std::string base = to_toml(default_config());
  auto error_of = [&](const std::string& table) -> std::string {
    try {
      parse_config(base + "\n[controller.force_ref_schedule]\n" + table, "bad.toml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"\"fast\" = 300.0\n", "quoted number"},
      {"\"-1.0\" = 300.0\n", "must be >= 0.001 m/s"},
      {"\"2.0\" = -5.0\n", ">= 0"},
      {"\"2.0\" = \"high\"\n", "must be a number"},
      {"\"2.0\" = 300.0\n\"2.00\" = 310.0\n", "listed twice"},
  };
  for (const auto& [table, expected] : cases) {
    const std::string m = error_of(table);
    EXPECT_NE(m.find("bad.toml"), std::string::npos) << table << ": " << m;
    EXPECT_NE(m.find("force_ref_schedule"), std::string::npos) << table << ": " << m;
    EXPECT_NE(m.find(expected), std::string::npos) << table << ": " << m;
  }
}

class ScheduleRun : public ::testing::TestWithParam<IntegratorKind> {};

// An impact with a schedule is the impact with the interpolated threshold (the same run: the
// same figures bit for bit).
TEST_P(ScheduleRun, IsTheRunWithTheScheduledThreshold) {
  Scenario with = testing::reference_impact();
  with.controller.schedule_speed = {4.0, 6.0};
  with.controller.schedule_force_ref = {500.0, 700.0};
  with.controller.speed_error = 0.1;  // measured 5.5 m/s: 650 N
  Scenario plain = testing::reference_impact();
  plain.controller.force_ref = 650.0;
  SimulationOptions o;
  o.integrator = GetParam();
  o.settings.rtol = 1e-8;
  const SimulationResult a = simulate(with, o);
  const SimulationResult b = simulate(plain, o);
  ASSERT_TRUE(a.ok()) << a.message;
  EXPECT_EQ(a.valve_switches, b.valve_switches);
  EXPECT_EQ(a.impact_figures.peak_deceleration, b.impact_figures.peak_deceleration);
  EXPECT_EQ(a.impact_figures.stroke_used, b.impact_figures.stroke_used);
  plain.controller.force_ref = 600.0;  // the schedule really changes the run
  EXPECT_NE(simulate(plain, o).impact_figures.peak_deceleration,
            a.impact_figures.peak_deceleration);
}

INSTANTIATE_TEST_SUITE_P(BothPaths, ScheduleRun,
                         ::testing::Values(IntegratorKind::kFast, IntegratorKind::kCvode),
                         [](const auto& info) { return integrator_name(info.param); });

}  // namespace
}  // namespace paa
