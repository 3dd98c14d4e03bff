// simulate_command_test.cpp: `paa simulate` (app/simulate_command.h) run in-process into
// a temporary folder: the files it writes, summary.json against a direct simulate() call, the
// flags, a bad configuration (InputError naming the file, nothing written) and a failed
// simulation (exit code 2, summary.json with the status).
#include "app/simulate_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/io.h"
#include "app/report_json.h"
#include "core/config.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

// A small triangle test: one cycle of 2 x 0.01 m at 0.25 m/s, CTRL 100 N; the other tables
// keep default_config()'s values.
const char* kTriangleToml = R"([initial]
pressure = 0.3e6
temperature = 292.0

[controller]
force_ref = 100.0
hysteresis = 10.0
sample_period = 0.0
delay = 0.0

[test]
drive = "triangle"
amplitude = 0.01
speed = 0.25
cycles = 2
)";

nlohmann::json read_json(const fs::path& path) {
  return nlohmann::json::parse(read_file(path.string()));
}

// Every key of the direct call's summary_json is in the file with the same value.
void expect_summary_matches(const nlohmann::json& file, const SimulationResult& direct) {
  const nlohmann::json expected = summary_json(direct);
  for (const auto& [key, value] : expected.items()) {
    ASSERT_TRUE(file.contains(key)) << key;
    EXPECT_EQ(file[key], value) << key;
  }
}

TEST(SimulateCommand, DefaultConfigWritesEveryFileAndTheDirectFigures) {
  const fs::path dir = testing::fresh_dir() / "out";
  SimulateArgs args;
  args.out_dir = dir.string();
  std::ostringstream out;
  ASSERT_EQ(run_simulate(args, out), 0);
  for (const char* f : {"timeseries.csv", "summary.json", "displacement.png", "force.png",
                        "pressures.png", "force_displacement.png", "simulation.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  // A PNG file starts with its signature.
  const std::string png = read_file((dir / "force.png").string());
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");

  const nlohmann::json s = read_json(dir / "summary.json");
  for (const char* key :
       {"stroke_used", "peak_deceleration", "peak_force", "rebound_speed", "dissipated_energy",
        "absorbed_fraction", "force_stroke_efficiency", "bottomed_out", "peak_pressure",
        "valve_switches", "steps", "rhs_evaluations", "units", "status", "config_source",
        "integrator", "rtol", "gas_model"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["config_source"], "<built-in default>");
  EXPECT_EQ(s["integrator"], "fast");
  EXPECT_EQ(s["rtol"], 1e-8);
  EXPECT_EQ(s["status"], "separated");  // the default impact stops the body and rebounds

  // The same scenario called directly: the built-in default, fast path, rtol 1e-8.
  SimulationOptions o;
  o.integrator = IntegratorKind::kFast;
  o.settings.rtol = 1e-8;
  const SimulationResult direct = simulate(make_scenario(default_config()), o);
  ASSERT_TRUE(direct.ok());
  expect_summary_matches(s, direct);
  EXPECT_EQ(s["peak_temperature_C"].get<double>(),
            direct.impact_figures.peak_temperature_C.value());
  EXPECT_EQ(s["peak_temperature_D"].get<double>(),
            direct.impact_figures.peak_temperature_D.value());
  // The review figure draws what the run is read against: the stroke and the relay's
  // thresholds F_ref +- dF of the default (600 +- 10 N).
  const std::string script = read_file((dir / "simulation.gp").string());
  EXPECT_NE(script.find("stroke s = 100 mm"), std::string::npos);
  EXPECT_NE(script.find("opens: F_ref + dF = 610 N"), std::string::npos);
  EXPECT_NE(script.find("closes: F_ref - dF = 590 N"), std::string::npos);
  EXPECT_NE(script.find("column('T_D [K]')"), std::string::npos);
  // The default impact stops the body inside the stroke (MODEL.md 6 figures are sensible).
  EXPECT_FALSE(s["bottomed_out"].get<bool>());
  EXPECT_GT(s["stroke_used"].get<double>(), 0.0);
  EXPECT_LT(s["stroke_used"].get<double>(), 0.1);

  // The time series: the issue's columns, starting at rest on the rod at z = 0 with v0.
  const std::string csv = read_file((dir / "timeseries.csv").string());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t [s],z [m],zdot [m/s],F_e [N],F_gas [N],p_C [Pa],p_D [Pa],T_C [K],T_D [K],m_C [kg],"
            "m_D [kg],valve [-]");
  // Issue 13 section 3: every CSV the command writes names each column's unit.
  EXPECT_EQ(testing::csv_columns_without_unit(dir), std::vector<std::string>{});
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 100);
  EXPECT_NE(out.str().find("peak force"), std::string::npos);
  EXPECT_NE(out.str().find(" N\n"), std::string::npos);
}

// --set table.key=value (core/overrides.h) on the command: the run is the config with that
// value, and summary.json's provenance records it (with the format tag and the build).
TEST(SimulateCommand, SetOverridesAValueAndTheProvenanceRecordsIt) {
  const fs::path root = testing::fresh_dir();
  SimulateArgs args;
  args.out_dir = (root / "o").string();
  args.plots = false;
  args.sets = {"device.friction=40", "test.speed=3"};
  std::ostringstream out;
  ASSERT_EQ(run_simulate(args, out), 0);
  const nlohmann::json s = read_json(root / "o" / "summary.json");
  EXPECT_EQ(s["format"], "paa-simulate/1");
  EXPECT_EQ(s["provenance"]["overrides"],
            nlohmann::json::array({"device.friction=40", "test.speed=3"}));
  EXPECT_EQ(s["provenance"]["input"], "<built-in default>");
  EXPECT_FALSE(s["provenance"]["commit"].get<std::string>().empty());
  Config c = default_config();
  c.device.friction = 40;
  c.drive.impact.speed = 3;
  SimulationOptions o;
  o.settings.rtol = 1e-8;
  const SimulationResult direct = simulate(make_scenario(c), o);
  ASSERT_TRUE(direct.ok());
  EXPECT_EQ(s["stroke_used"].get<double>(), direct.impact_figures.stroke_used.value());
  // A bad override is refused like the same value in a file, naming the override.
  args.sets = {"device.friction=-1"};
  try {
    run_simulate(args, out);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(--set device.friction=-1): [device] friction"),
              std::string::npos)
        << e.what();
  }
}

// A config's [effects] tables reach the simulation (issue 11 writes calibrated.toml this way):
// viscous friction brakes the impact in a shorter stroke, and summary.json names the effect.
TEST(SimulateCommand, EffectsTablesOfTheConfigAreSimulatedAndReported) {
  const fs::path root = testing::fresh_dir();
  const std::string impact = "[test]\ndrive = \"impact\"\nmass = 5.0\nspeed = 5.0\n";
  testing::write_file(root / "a.toml", impact);
  testing::write_file(root / "b.toml", impact + "[effects.viscous_friction]\ndamping = 200.0\n");
  double stroke[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    SimulateArgs args;
    args.config_path = (root / (k ? "b.toml" : "a.toml")).string();
    args.out_dir = (root / (k ? "ob" : "oa")).string();
    args.plots = false;
    std::ostringstream out;
    ASSERT_EQ(run_simulate(args, out), 0);
    const nlohmann::json s = read_json(fs::path(args.out_dir) / "summary.json");
    stroke[k] = s["stroke_used"].get<double>();
    EXPECT_EQ(s.contains("effects"), k == 1);
    if (k == 1) EXPECT_EQ(s["effects"]["viscous_friction"]["damping"], 200.0);
  }
  // 200 N s/m at up to 5 m/s is up to 1 kN beside the gas force: clearly less stroke.
  EXPECT_LT(stroke[1], 0.9 * stroke[0]);
}

TEST(SimulateCommand, TriangleConfigFileOnCvodeWithThePolytropicModel) {
  const fs::path root = testing::fresh_dir();
  const fs::path config = root / "triangle.toml";
  testing::write_file(config, kTriangleToml);
  SimulateArgs args;
  args.config_path = config.string();
  args.out_dir = (root / "out").string();
  args.integrator = IntegratorKind::kCvode;
  args.rtol = 1e-7;
  args.gas_model = GasModel::kPolytropic;
  args.points = 500;
  args.plots = false;
  std::ostringstream out;
  ASSERT_EQ(run_simulate(args, out), 0);
  EXPECT_TRUE(fs::exists(root / "out" / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(root / "out" / "force.png"));  // --no-plots

  const nlohmann::json s = read_json(root / "out" / "summary.json");
  for (const char* key : {"peak_force", "min_force", "peak_pressure_C", "peak_pressure_D",
                          "energy_per_cycle", "valve_switches", "steps", "rhs_evaluations"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["integrator"], "cvode");
  EXPECT_EQ(s["gas_model"], "polytropic");
  EXPECT_EQ(s["config_source"], config.string());
  ASSERT_EQ(s["energy_per_cycle"].size(), 2u);

  // Direct call: the polytropic exponent defaults to kappa' = 1 + R/c_v.
  Scenario sc = make_scenario(load_config(config.string()));
  sc.options.gas_model = GasModel::kPolytropic;
  sc.options.polytropic_exponent = 1.0 + 296.8 / 743.0;
  EXPECT_EQ(s["polytropic_exponent"], sc.options.polytropic_exponent);
  SimulationOptions o;
  o.integrator = IntegratorKind::kCvode;
  o.settings.rtol = 1e-7;
  const SimulationResult direct = simulate(sc, o);
  ASSERT_TRUE(direct.ok());
  ASSERT_EQ(direct.kinematic_figures.energy_per_cycle.size(), 2u);
  expect_summary_matches(s, direct);
  // The relay holds |F_gas| within F_ref + dF: F_e within that plus the friction (15 N).
  EXPECT_LE(s["peak_force"].get<double>(), 100.0 + 10.0 + 15.0 + 1e-6);
  EXPECT_GT(s["valve_switches"].get<long>(), 0);

  // 500 intervals over the run: 501 samples (the start included) plus the header.
  const std::string csv = read_file((root / "out" / "timeseries.csv").string());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 502);
}

TEST(SimulateCommand, BadConfigThrowsNamingTheFileAndWritesNothing) {
  const fs::path root = testing::fresh_dir();
  const fs::path config = root / "broken.toml";
  testing::write_file(config, std::string(kTriangleToml) + "\n[device]\nvolume_C0 = -1e-5\n");
  SimulateArgs args;
  args.config_path = config.string();
  args.out_dir = (root / "out").string();
  std::ostringstream out;
  try {
    run_simulate(args, out);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.toml"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root / "out"));
  EXPECT_TRUE(out.str().empty());

  // A missing file is a InputError naming it too.
  args.config_path = (root / "absent.toml").string();
  EXPECT_THROW(run_simulate(args, out), InputError);
  EXPECT_FALSE(fs::exists(root / "out"));
}

TEST(SimulateCommand, InconsistentFlagsAreConfigErrors) {
  const fs::path root = testing::fresh_dir();
  SimulateArgs args;
  args.out_dir = (root / "out").string();
  args.polytropic_exponent = 1.2;  // without --model polytropic
  std::ostringstream out;
  EXPECT_THROW(run_simulate(args, out), InputError);
  args.gas_model = GasModel::kPolytropic;
  args.polytropic_exponent = -1.0;
  EXPECT_THROW(run_simulate(args, out), InputError);
  args.polytropic_exponent.reset();
  args.rtol = 0.0;
  EXPECT_THROW(run_simulate(args, out), InputError);
  EXPECT_FALSE(fs::exists(root / "out"));
}

TEST(SimulateCommand, FailedSimulationWritesItsStatusAndReturnsTwo) {
  const fs::path dir = testing::fresh_dir() / "out";
  SimulateArgs args;
  args.out_dir = dir.string();
  args.max_steps = 3;  // the default impact needs some 35 accepted steps
  std::ostringstream out;
  EXPECT_EQ(run_simulate(args, out), 2);
  const nlohmann::json s = read_json(dir / "summary.json");
  EXPECT_EQ(s["status"], "work_budget_exceeded");
  EXPECT_TRUE(s.contains("message"));
  EXPECT_FALSE(s["message"].get<std::string>().empty());
  // A failed run has no figures: null, never a number (it wrote absorbed_fraction 0.099 and
  // stroke_used 0 before).
  for (const char* key : {"stroke_used", "absorbed_fraction", "peak_deceleration", "peak_force",
                          "rebound_speed", "dissipated_energy", "force_stroke_efficiency",
                          "peak_pressure", "work_to_stop", "contact_time"})
    EXPECT_TRUE(s.at(key).is_null()) << key;
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(dir / "force.png"));
}

// The issue's two other cases, as a user runs them: a heavy body (M = 50 kg at the defaults)
// bottoms out, and a short max_time cuts the impact. Both write their outputs and exit 3; the
// figures that mean nothing then are null (it reported efficiencies of 1.39 and 1.82, a
// peak deceleration without the end-stop hit and the inbound speed as the rebound speed).
TEST(SimulateCommand, BottomedOutAndTimeLimitedImpactsReturnThreeWithNulls) {
  struct Case {
    const char* test_table;
    const char* status;
    std::vector<const char*> null_keys, number_keys;
  };
  const Case cases[] = {
      {"[test]\ndrive = \"impact\"\nmass = 50.0\nspeed = 5.0\n",
       "bottomed_out",
       {"force_stroke_efficiency", "peak_deceleration", "peak_force", "rebound_speed",
        "dissipated_energy", "absorbed_fraction"},
       {"stroke_used", "speed_at_end_stop", "work_to_stop"}},
      {"[test]\ndrive = \"impact\"\nmass = 5.0\nspeed = 5.0\nmax_time = 0.01\n",
       "time_limit",
       {"force_stroke_efficiency", "rebound_speed", "peak_deceleration", "absorbed_fraction",
        "speed_at_end_stop"},
       {}},
  };
  for (const Case& c : cases) {
    const fs::path root = testing::fresh_dir() / c.status;
    fs::create_directories(root);
    testing::write_file(root / "impact.toml", c.test_table);
    SimulateArgs args;
    args.config_path = (root / "impact.toml").string();
    args.out_dir = (root / "out").string();
    args.plots = false;
    std::ostringstream out;
    EXPECT_EQ(run_simulate(args, out), 3) << c.status;
    const nlohmann::json s = read_json(root / "out" / "summary.json");
    EXPECT_EQ(s["status"], c.status);
    for (const char* key : c.null_keys) EXPECT_TRUE(s.at(key).is_null()) << c.status << " " << key;
    for (const char* key : c.number_keys)
      EXPECT_TRUE(s.at(key).is_number()) << c.status << " " << key;
    EXPECT_TRUE(fs::exists(root / "out" / "timeseries.csv"));
    EXPECT_NE(out.str().find("undefined"), std::string::npos) << out.str();
  }
}

}  // namespace
}  // namespace paa
