// simulate_speeds_test.cpp: `paa simulate --speeds START:STOP:COUNT` (studies/simulate_speeds.h):
// the range, its strict errors, and a run at several speeds equal to single runs.
#include "studies/simulate_speeds.h"

#include <gtest/gtest.h>

#include <sstream>

#include "app/io.h"
#include "app/simulate_command.h"
#include "core/config.h"
#include "core/input_error.h"
#include "core/simulate.h"
#include "core/text.h"
#include "tests/test_support.h"

namespace paa {
namespace {

TEST(SpeedRange, ParsesStartStopCount) {
  EXPECT_EQ(parse_speed_range("1:5:9"),
            (std::vector<double>{1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0}));
  EXPECT_EQ(parse_speed_range("2:2:1"), (std::vector<double>{2.0}));
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"1:5", "START:STOP:COUNT"},      {"1:5:9:2", "START:STOP:COUNT"},
      {"a:5:9", "'a' is not a number"}, {"1:5:0", "integer in [1, 10000]"},
      {"1:5:2.5", "integer"},           {"5:1:3", "STOP must be >= START"},
      {"1:5:1", "COUNT 1 needs"},       {"2:2:3", "needs COUNT 1"},
      {"0:5:3", "must be >= 0.001 m/s"}};
  for (const auto& [text, expected] : bad) {
    try {
      parse_speed_range(text);
      ADD_FAILURE() << text << " accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("--speeds " + text), std::string::npos) << m;
      EXPECT_NE(m.find(expected), std::string::npos) << m;
    }
  }
}

TEST(SimulateSpeeds, RowsAreTheSingleRuns) {
  const auto dir = testing::fresh_dir("speeds");
  SimulateArgs a;  // the built-in impact (5 kg, F_ref 600 N)
  a.out_dir = (dir / "many").string();
  a.speeds = "3:5:2";
  std::ostringstream out;
  ASSERT_EQ(run_simulate(a, out), 0) << out.str();
  const std::string csv = read_file((dir / "many" / "speeds.csv").string());
  EXPECT_EQ(testing::csv_columns_without_unit(dir / "many"), std::vector<std::string>{});
  SimulateArgs one;
  one.out_dir = (dir / "one").string();  // the built-in default runs at 5 m/s
  std::ostringstream out1;
  ASSERT_EQ(run_simulate(one, out1), 0);
  const SimulateSetup s = simulate_setup(one);
  const SimulationResult r = simulate(s.scenario, s.options);
  // The last row is the 5 m/s run: the same figures as the single run.
  const std::string last = csv.substr(csv.rfind("\n5,"));
  EXPECT_NE(last.find(format_number(r.impact_figures.peak_deceleration.value())), std::string::npos)
      << last;
  EXPECT_NE(out.str().find("| 3.000 |"), std::string::npos) << out.str();
  // A kinematic config has no impact speed.
  Config c = default_config();
  c.drive.kind = DriveKind::kTriangle;
  c.drive.triangle = {0.04, 0.25, 2};
  write_file_atomic((dir / "tri.toml").string(), to_toml(c));
  SimulateArgs tri;
  tri.config_path = (dir / "tri.toml").string();
  tri.speeds = "1:2:2";
  tri.out_dir = (dir / "tri").string();
  EXPECT_THROW(run_simulate(tri, out), InputError);
}

}  // namespace
}  // namespace paa
