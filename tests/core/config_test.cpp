// config_test.cpp: TOML -> Config (core/config.h): defaults, the key rules, strictness levels,
// the kinematic table drive and the to_toml round trip. Also the Device helpers of device.h
// that config relies on (validate, chamber_geometry).
#include "core/config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/recording.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

// A TOML document as ordered tables of ordered "key = value" lines, so that a test can change,
// add or remove one key and render the text.
struct Doc {
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> tables;

  Doc& set(const std::string& table, const std::string& key, const std::string& value) {
    for (auto& [name, keys] : tables) {
      if (name != table) continue;
      for (auto& [k, v] : keys) {
        if (k == key) {
          v = value;
          return *this;
        }
      }
      keys.emplace_back(key, value);
      return *this;
    }
    tables.push_back({table, {{key, value}}});
    return *this;
  }
  Doc& erase(const std::string& table, const std::string& key) {
    for (auto& [name, keys] : tables) {
      if (name != table) continue;
      std::erase_if(keys, [&](const auto& kv) { return kv.first == key; });
    }
    return *this;
  }
  Doc& erase_table(const std::string& table) {
    std::erase_if(tables, [&](const auto& t) { return t.first == table; });
    return *this;
  }
  std::string text() const {
    std::string out;
    for (const auto& [name, keys] : tables) {
      out += "[" + name + "]\n";
      for (const auto& [k, v] : keys) out += k + " = " + v + "\n";
      out += "\n";
    }
    return out;
  }
};

// RECORDINGS.md's example with a sine test (the project's own files accept every drive).
Doc valid_doc() {
  Doc d;
  d.set("device", "bore", "0.032")
      .set("device", "piston_area", "8.042e-4")
      .set("device", "rod_area", "7.854e-5")
      .set("device", "volume_C0", "9.402e-5")
      .set("device", "volume_D0", "1.165e-5")
      .set("device", "stroke", "0.1")
      .set("device", "valve_area", "3.0e-6")
      .set("device", "discharge_coefficient", "0.6")
      .set("device", "friction", "15.0")
      .set("device", "heat_transfer_coefficient", "20.0");
  d.set("gas", "R", "296.8").set("gas", "cv", "743.0").set("gas", "cp", "1039.0");
  d.set("gas", "kappa", "1.4");
  d.set("ambient", "pressure", "100e3").set("ambient", "temperature", "292.0");
  d.set("initial", "pressure", "0.5e6").set("initial", "temperature", "292.0");
  d.set("controller", "force_ref", "300.0").set("controller", "hysteresis", "10.0");
  d.set("controller", "sample_period", "0.0").set("controller", "delay", "0.0");
  d.set("test", "drive", "\"sine\"")
      .set("test", "amplitude", "0.04")
      .set("test", "frequency", "1.0")
      .set("test", "cycles", "2")
      .set("test", "note", "\"paper Fig. 9\"");
  return d;
}

// The message of the InputError that parsing `text` throws ("" if none is thrown).
std::string error_of(const std::string& text, bool strict = false,
                     const std::string& base_dir = ".") {
  try {
    if (strict) {
      parse_config_strict(text, "a.toml", base_dir);
    } else {
      parse_config(text, "a.toml", base_dir);
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kCsv = "t,z,F\n0,0,1\n0.1,0.01,2\n0.25,0.02,3\n";

TEST(DefaultConfig, IsThePaperDeviceOnTheDefaultImpact) {
  const Config c = default_config();
  EXPECT_EQ(c.device.geometry.bore, 0.032);
  EXPECT_EQ(c.device.geometry.piston_area, 8.042e-4);
  EXPECT_EQ(c.device.geometry.rod_area, 7.854e-5);
  EXPECT_EQ(c.device.geometry.volume_C0, 9.402e-5);
  EXPECT_EQ(c.device.geometry.volume_D0, 1.165e-5);
  EXPECT_EQ(c.device.geometry.stroke, 0.1);
  EXPECT_EQ(c.device.valve_area, 3.0e-6);
  EXPECT_EQ(c.drive.kind, DriveKind::kImpact);
  EXPECT_EQ(c.drive.impact.mass, 5.0);
  EXPECT_EQ(c.drive.impact.speed, 5.0);
  EXPECT_EQ(c.controller.force_ref, 600.0);
  EXPECT_EQ(c.controller.hysteresis, 10.0);
  EXPECT_EQ(c.initial.pressure_C, 0.5e6);
  EXPECT_EQ(c.initial.pressure_D, 0.5e6);
  EXPECT_EQ(c.initial.temperature_C, 292.0);
  EXPECT_EQ(c.initial.temperature_D, 292.0);
  EXPECT_EQ(validate(c.device), "");
}

TEST(ParseConfig, EmptyFileIsTheDefault) {
  const Config c = parse_config("", "empty.toml");
  EXPECT_EQ(to_toml(c), to_toml(default_config()));
  EXPECT_EQ(c.source, "empty.toml");
}

TEST(ParseConfig, AbsentTablesKeepTheirDefaults) {
  const Config c = parse_config("[controller]\nforce_ref = 450\nhysteresis = 5\n", "a.toml");
  EXPECT_EQ(c.controller.force_ref, 450.0);  // integer accepted for a float
  EXPECT_EQ(c.controller.hysteresis, 5.0);
  EXPECT_EQ(c.device.geometry.volume_C0, 9.402e-5);
  EXPECT_EQ(c.drive.kind, DriveKind::kImpact);
}

TEST(ParseConfig, PresentTableMustBeComplete) {
  const std::string msg = error_of("[controller]\nforce_ref = 450\n");
  EXPECT_NE(msg.find("a.toml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[controller] hysteresis"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}

TEST(ParseConfig, ValidFileMapsEveryKey) {
  const Config c = parse_config(valid_doc().text(), "a.toml");
  EXPECT_EQ(c.device.geometry.bore, 0.032);
  EXPECT_EQ(c.device.geometry.piston_area, 8.042e-4);
  EXPECT_EQ(c.device.geometry.rod_area, 7.854e-5);
  EXPECT_EQ(c.device.geometry.volume_C0, 9.402e-5);
  EXPECT_EQ(c.device.geometry.volume_D0, 1.165e-5);
  EXPECT_EQ(c.device.geometry.stroke, 0.1);
  EXPECT_EQ(c.device.valve_area, 3.0e-6);
  EXPECT_EQ(c.device.discharge_coefficient, 0.6);
  EXPECT_EQ(c.device.friction, 15.0);
  EXPECT_EQ(c.device.heat_transfer_coefficient, 20.0);
  EXPECT_EQ(c.device.gas.R, 296.8);
  EXPECT_EQ(c.device.gas.cv, 743.0);
  EXPECT_EQ(c.device.gas.cp, 1039.0);
  EXPECT_EQ(c.device.gas.kappa, 1.4);
  EXPECT_EQ(c.device.ambient.pressure, 100e3);
  EXPECT_EQ(c.device.ambient.temperature, 292.0);
  EXPECT_EQ(c.initial.pressure_C, 0.5e6);
  EXPECT_EQ(c.initial.pressure_D, 0.5e6);
  EXPECT_EQ(c.initial.temperature_C, 292.0);
  EXPECT_EQ(c.initial.temperature_D, 292.0);
  EXPECT_EQ(c.controller.force_ref, 300.0);
  EXPECT_EQ(c.controller.hysteresis, 10.0);
  EXPECT_EQ(c.drive.kind, DriveKind::kSine);
  EXPECT_EQ(c.drive.sine.amplitude, 0.04);
  EXPECT_EQ(c.drive.sine.frequency, 1.0);
  EXPECT_EQ(c.drive.sine.cycles, 2);
  EXPECT_EQ(c.note, "paper Fig. 9");
  EXPECT_EQ(c.source, "a.toml");
}

TEST(ParseConfig, OptionalKeysTakeTheirDefaults) {
  Doc d = valid_doc();
  d.erase("device", "piston_area").erase("controller", "sample_period");
  d.erase("controller", "delay").erase("test", "note");
  d.set("controller", "force_ref", "0");
  const Config c = parse_config(d.text(), "a.toml");
  EXPECT_DOUBLE_EQ(c.device.geometry.piston_area, std::numbers::pi * 0.032 * 0.032 / 4);
  EXPECT_EQ(c.controller.sample_period, 0.0);
  EXPECT_EQ(c.controller.delay, 0.0);
  EXPECT_EQ(c.controller.force_ref, 0.0);
  EXPECT_EQ(c.note, "");
}

TEST(ParseConfig, PerChamberInitialValuesOverride) {
  Doc d = valid_doc();
  d.set("initial", "pressure_D", "0.3e6").set("initial", "temperature_C", "300");
  const Config c = parse_config(d.text(), "a.toml");
  EXPECT_EQ(c.initial.pressure_C, 0.5e6);
  EXPECT_EQ(c.initial.pressure_D, 0.3e6);
  EXPECT_EQ(c.initial.temperature_C, 300.0);
  EXPECT_EQ(c.initial.temperature_D, 292.0);
}

TEST(ParseConfig, EveryDrive) {
  Doc tri = valid_doc();
  tri.erase("test", "frequency").set("test", "drive", "\"triangle\"").set("test", "speed", "0.25");
  Config c = parse_config(tri.text(), "a.toml");
  EXPECT_EQ(c.drive.kind, DriveKind::kTriangle);
  EXPECT_EQ(c.drive.triangle.amplitude, 0.04);
  EXPECT_EQ(c.drive.triangle.speed, 0.25);
  EXPECT_EQ(c.drive.triangle.cycles, 2);

  Doc imp = valid_doc();
  imp.erase("test", "amplitude").erase("test", "frequency").erase("test", "cycles");
  imp.set("test", "drive", "\"impact\"").set("test", "mass", "7").set("test", "speed", "3.5");
  c = parse_config(imp.text(), "a.toml");
  EXPECT_EQ(c.drive.kind, DriveKind::kImpact);
  EXPECT_EQ(c.drive.impact.mass, 7.0);
  EXPECT_EQ(c.drive.impact.speed, 3.5);
  EXPECT_EQ(c.drive.impact.max_time, ImpactDrive{}.max_time);
  imp.set("test", "max_time", "0.5");
  EXPECT_EQ(parse_config(imp.text(), "a.toml").drive.impact.max_time, 0.5);
}

// One broken rule: the key to change, its new value, and words the message must hold.
struct RuleCase {
  std::string table, key, value, rule;
};

TEST(ParseConfig, EveryRuleNamesFileKeyAndRule) {
  const std::vector<RuleCase> cases = {
      {"device", "bore", "0", "must be >= 0.001 m"},
      {"device", "bore", "-0.03", "must be >= 0.001 m"},
      {"device", "piston_area", "0", "must be >= 1e-06 m^2"},
      {"device", "rod_area", "0", "must be >= 1e-08 m^2"},
      {"device", "rod_area", "8.042e-4", "must be < piston_area"},
      {"device", "rod_area", "1e-3", "must be < piston_area"},
      {"device", "volume_C0", "-1e-05", "= -1e-05: must be >= 1e-09 m^3"},
      {"device", "volume_D0", "0", "must be >= 1e-09 m^3"},
      {"device", "stroke", "0", "must be >= 0.0001 m"},
      {"device", "stroke", "0.2", "empties chamber C"},
      {"device", "valve_area", "-1e-6", "must be >= 0 m^2"},
      {"device", "discharge_coefficient", "0", "must be > 0"},
      {"device", "discharge_coefficient", "1.01", "must be <= 1"},
      {"device", "friction", "-1", "must be >= 0 N"},
      {"device", "heat_transfer_coefficient", "-0.1", "must be >= 0 W/(m^2 K)"},
      {"device", "bore", "nan", "must be finite"},
      {"device", "stroke", "inf", "must be finite"},
      {"device", "friction", "-inf", "must be finite"},
      {"device", "bore", "\"0.032\"", "must be a number, got a string"},
      {"device", "friction", "true", "must be a number, got a boolean"},
      {"gas", "R", "0", "must be >= 20 J/(kg K)"},
      {"gas", "cv", "-743", "must be >= 50 J/(kg K)"},
      {"gas", "cp", "0", "must be >= 50 J/(kg K)"},
      {"gas", "kappa", "1", "must be > 1 ("},
      {"gas", "kappa", "0.9", "must be > 1 ("},
      {"ambient", "pressure", "0", "must be >= 1000 Pa"},
      {"ambient", "temperature", "-1", "must be >= 100 K"},
      {"initial", "pressure", "0", "must be >= 1000 Pa"},
      {"initial", "temperature", "0", "must be >= 100 K"},
      {"initial", "pressure_C", "-1", "must be >= 1000 Pa"},
      {"initial", "pressure_D", "0", "must be >= 1000 Pa"},
      {"initial", "temperature_C", "0", "must be >= 100 K"},
      {"initial", "temperature_D", "-5", "must be >= 100 K"},
      {"controller", "force_ref", "-1", "must be >= 0 N"},
      {"controller", "hysteresis", "-1", "must be >= 0 N"},
      {"controller", "hysteresis", "0", "switches infinitely often"},
      {"controller", "sample_period", "-1e-3", "must be >= 0 s"},
      {"controller", "delay", "-1e-3", "must be >= 0 s"},
      {"test", "amplitude", "0", "must be >= 1e-06 m"},
      {"test", "amplitude", "0.06", "must be <= [device] stroke"},
      {"test", "frequency", "0", "must be >= 0.0001 Hz"},
      {"test", "cycles", "0", "must be an integer in [1, 100000]"},
      {"test", "cycles", "100001", "must be an integer in [1, 100000]"},
      {"test", "cycles", "2.0", "must be an integer, got a float"},
      {"test", "cycles", "\"2\"", "must be an integer, got a string"},
      {"test", "drive", "\"spline\"", "must be one of"},
      {"test", "drive", "3", "must be a string, got an integer"},
      {"test", "note", "1", "must be a string"},
      {"test", "speed", "1.0", "unknown key for drive = \"sine\""},
      {"device", "bore_diameter", "0.032", "unknown key"},
      {"gas", "gamma", "1.4", "unknown key"},
      // Values no absorber has: refused with the unit they were probably given in.
      {"initial", "pressure", "5", "was it given in bar (5 bar = 500000 Pa)"},
      {"initial", "pressure", "0.5", "MPa (0.5 MPa = 500000 Pa)"},
      {"initial", "temperature", "20", "degrees Celsius (20 degrees Celsius = 293.15 K)"},
      {"ambient", "temperature", "1e308", "must be <= 1000 K"},
      {"gas", "R", "1e308", "must be <= 5000 J/(kg K)"},
      {"device", "bore", "32", "was it given in mm (32 mm = 0.032 m)?"},
      {"device", "stroke", "5e-324", "must be >= 0.0001 m"},
      {"device", "volume_C0", "1e308", "must be <= 1 m^3"},
      {"test", "frequency", "1e308", "must be <= 1000 Hz"},
  };
  for (const RuleCase& c : cases) {
    const std::string msg = error_of(valid_doc().set(c.table, c.key, c.value).text());
    SCOPED_TRACE("[" + c.table + "] " + c.key + " = " + c.value + " -> " + msg);
    // "a.toml:LINE:COLUMN: [table] key ...": the file, where the value is, and the key.
    EXPECT_EQ(msg.rfind("a.toml:", 0), 0u);
    EXPECT_NE(msg.find(": [" + c.table + "] " + c.key), std::string::npos);
    EXPECT_NE(msg.find(c.rule), std::string::npos);
  }
}

TEST(ParseConfig, RuleBoundariesAreAccepted) {
  const std::vector<RuleCase> valid = {
      {"device", "valve_area", "0", ""},             // sealed gas spring
      {"device", "discharge_coefficient", "1", ""},  // upper bound included
      {"device", "friction", "0", ""},
      {"device", "heat_transfer_coefficient", "0", ""},
      {"device", "stroke", "0.11", ""},   // V_C0 - A1 s = 5.5e-6 > 0
      {"test", "amplitude", "0.05", ""},  // 2 a = stroke
      {"test", "cycles", "100000", ""},
      {"controller", "force_ref", "0", ""},
      {"device", "bore", "1", ""},  // integer for a float
  };
  for (const RuleCase& c : valid) {
    SCOPED_TRACE("[" + c.table + "] " + c.key + " = " + c.value);
    EXPECT_EQ(error_of(valid_doc().set(c.table, c.key, c.value).text()), "");
  }
  // Zero hysteresis is fine when the relay is sampled, or when there is no valve.
  Doc d = valid_doc();
  d.set("controller", "hysteresis", "0").set("controller", "sample_period", "1e-3");
  EXPECT_EQ(error_of(d.text()), "");
  d.set("controller", "sample_period", "0").set("device", "valve_area", "0");
  EXPECT_EQ(error_of(d.text()), "");
}

TEST(ParseConfig, HysteresisRuleSeesTheDefaultDevice) {
  // [device] absent: the default device has a valve, so dF = 0 with an ideal relay is refused.
  const std::string msg = error_of("[controller]\nforce_ref = 300\nhysteresis = 0\n");
  EXPECT_NE(msg.find("[controller] hysteresis = 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("switches infinitely often"), std::string::npos) << msg;
}

TEST(ParseConfig, UnknownTableAndNonTable) {
  std::string msg = error_of(valid_doc().text() + "[devise]\nbore = 1\n");
  EXPECT_NE(msg.find("a.toml: [devise]: unknown table"), std::string::npos) << msg;
  msg = error_of("device = 3\n");
  EXPECT_NE(msg.find("a.toml: device: must be a table"), std::string::npos) << msg;
  msg = error_of("[[device]]\nbore = 1\n");
  EXPECT_NE(msg.find("must be a table, got an array"), std::string::npos) << msg;
  msg = error_of("[device]\nsub.x = 1\n");
  EXPECT_NE(msg.find("[device] sub: unknown key"), std::string::npos) << msg;
  // No key takes an array or an inline table: refused before the key checks.
  msg = error_of(valid_doc().set("device", "friction", "[1, 2]").text());
  EXPECT_NE(msg.find("a.toml:10:12: TOML syntax error: an array or inline table"),
            std::string::npos)
      << msg;
  msg = error_of("[device]\nbore = { x = 1 }\n");
  EXPECT_NE(msg.find("a.toml:2:8: TOML syntax error: an array or inline table"), std::string::npos)
      << msg;
}

TEST(ParseConfig, MissingDriveKeys) {
  for (const char* key : {"drive", "amplitude", "frequency", "cycles"}) {
    const std::string msg = error_of(valid_doc().erase("test", key).text());
    EXPECT_NE(msg.find(std::string("a.toml: [test] ") + key + ": missing"), std::string::npos)
        << msg;
  }
}

TEST(ParseConfig, SyntaxErrorNamesFileAndLine) {
  const std::string msg = error_of("[device]\nbore = = 3\n");
  EXPECT_EQ(msg.rfind("a.toml:2:", 0), 0u) << msg;
  EXPECT_NE(msg.find("TOML syntax error"), std::string::npos) << msg;
}

TEST(ParseConfig, MalformedTableHeaderIsASyntaxError) {
  // toml++ 3.3.0 asserts on these in builds with assertions on (config.cpp, prescan_toml).
  for (const char* text : {"[[[a]]]\n", "[[=\n",
                           "[\x7f"
                           "5\n",
                           "[\n", "[[\x01]]\n", "[test]\nnote = 'x'\n[ [[x]]\n"}) {
    const std::string msg = error_of(text);
    EXPECT_EQ(msg.rfind("a.toml:", 0), 0u) << msg;
    EXPECT_NE(msg.find("TOML syntax error"), std::string::npos) << msg;
  }
  // Brackets inside strings are not headers.
  Doc d = valid_doc();
  d.set("test", "note", "\"\"\"\n[[[ not a header\n[=\"\"\"\"");
  EXPECT_EQ(error_of(d.text()), "");
  EXPECT_EQ(parse_config(d.text(), "a.toml").note, "[[[ not a header\n[=\"");
  d.set("test", "note", "'''\n[[[ literal\n'''");
  EXPECT_EQ(error_of(d.text()), "");
}

TEST(ParseConfig, NonAsciiOnlyInStringsAndComments) {
  // Outside strings and comments TOML 1.0 has no non-ASCII text; toml++ 3.3.0 reaches
  // undefined behaviour on some of it, so config.cpp reports it first (prescan_toml).
  for (const char* text : {"[test]\nnote\xef\xb3\xbf = 1\n", "[device]\nbore = 1\xc3\xa9\n",
                           "\xc3\xa9 = 1\n", "[test]\nnote = \"\"\"\\\xc3\xa9\"\"\"\n",
                           "[test]\nnote = \"\"\"x\\\n  \xc3\xa9\"\"\"\n"}) {
    const std::string msg = error_of(text);
    EXPECT_EQ(msg.rfind("a.toml:", 0), 0u) << msg;
    EXPECT_NE(msg.find("TOML syntax error"), std::string::npos) << msg;
  }
  EXPECT_NE(error_of("[test]\nnote = \"\"\"x\\\n  \xc3\xa9\"\"\"\n").find("line-ending backslash"),
            std::string::npos);
  Doc d = valid_doc();
  d.set("test", "note", "\"Mikulowski \xc3\xa9t\xc3\xa9 \xe2\x80\x94 test\" # comment \xc3\xa9");
  EXPECT_EQ(parse_config(d.text(), "a.toml").note,
            "Mikulowski \xc3\xa9t\xc3\xa9 \xe2\x80\x94 test");
}

TEST(ParseConfigStrict, EveryRequiredKeyIsRequired) {
  const fs::path dir = testing::fresh_dir();
  testing::write_file(dir / "a.csv", kCsv);
  Doc d = valid_doc();
  d.erase("test", "amplitude").erase("test", "frequency").erase("test", "cycles");
  d.set("test", "drive", "\"kinematic\"");
  ASSERT_EQ(error_of(d.text(), true, dir.string()), "");

  const std::vector<std::pair<std::string, std::string>> required = {
      {"device", "bore"},
      {"device", "rod_area"},
      {"device", "volume_C0"},
      {"device", "volume_D0"},
      {"device", "stroke"},
      {"device", "valve_area"},
      {"device", "discharge_coefficient"},
      {"device", "friction"},
      {"device", "heat_transfer_coefficient"},
      {"gas", "R"},
      {"gas", "cv"},
      {"gas", "cp"},
      {"gas", "kappa"},
      {"ambient", "pressure"},
      {"ambient", "temperature"},
      {"initial", "pressure"},
      {"initial", "temperature"},
      {"controller", "force_ref"},
      {"controller", "hysteresis"},
      {"test", "drive"},
  };
  for (const auto& [table, key] : required) {
    Doc broken = d;
    broken.erase(table, key);
    const std::string msg = error_of(broken.text(), true, dir.string());
    EXPECT_NE(msg.find("a.toml: [" + table + "] " + key + ": missing"), std::string::npos)
        << table << " " << key << ": " << msg;
  }
  for (const auto& [table, key] :
       std::vector<std::pair<std::string, std::string>>{{"device", "piston_area"},
                                                        {"controller", "sample_period"},
                                                        {"controller", "delay"},
                                                        {"test", "note"}}) {
    Doc fine = d;
    fine.erase(table, key);
    EXPECT_EQ(error_of(fine.text(), true, dir.string()), "") << table << " " << key;
  }
  for (const char* table : {"device", "gas", "ambient", "initial", "controller", "test"}) {
    Doc broken = d;
    broken.erase_table(table);
    const std::string msg = error_of(broken.text(), true, dir.string());
    EXPECT_NE(msg.find(std::string("a.toml: [") + table + "]: missing table"), std::string::npos)
        << msg;
    // The project's own files accept the same document.
    EXPECT_EQ(error_of(broken.text(), false, dir.string()), "") << table;
  }
}

TEST(ParseConfigStrict, DriveMustBeKinematicWithoutRecordingKey) {
  const fs::path dir = testing::fresh_dir();
  testing::write_file(dir / "a.csv", kCsv);
  std::string msg = error_of(valid_doc().text(), true, dir.string());
  EXPECT_NE(msg.find("[test] drive = \"sine\": must be \"kinematic\""), std::string::npos) << msg;
  Doc d = valid_doc();
  d.erase("test", "amplitude").erase("test", "frequency").erase("test", "cycles");
  d.set("test", "drive", "\"kinematic\"").set("test", "recording", "\"a.csv\"");
  msg = error_of(d.text(), true, dir.string());
  EXPECT_NE(msg.find("[test] recording: unknown key in a recording"), std::string::npos) << msg;
}

TEST(KinematicDrive, ReadsTheNamedCsvRelativeToTheToml) {
  const fs::path dir = testing::fresh_dir();
  fs::create_directories(dir / "data");
  testing::write_file(dir / "data" / "run.csv", kCsv);
  Doc d = valid_doc();
  d.erase("test", "amplitude").erase("test", "frequency").erase("test", "cycles");
  d.set("test", "drive", "\"kinematic\"").set("test", "recording", "\"data/run.csv\"");
  testing::write_file(dir / "design.toml", d.text());
  const Config c = load_config((dir / "design.toml").string());
  EXPECT_EQ(c.drive.kind, DriveKind::kTable);
  EXPECT_EQ(c.drive.table.t, (std::vector<double>{0, 0.1, 0.25}));
  EXPECT_EQ(c.drive.table.z, (std::vector<double>{0, 0.01, 0.02}));
  EXPECT_TRUE(fs::equivalent(c.drive.table.source, dir / "data" / "run.csv"));
}

TEST(KinematicDrive, DefaultsToTheCsvWithTheSameStem) {
  const fs::path dir = testing::fresh_dir();
  Doc d = valid_doc();
  d.erase("test", "amplitude").erase("test", "frequency").erase("test", "cycles");
  d.set("test", "drive", "\"kinematic\"");
  testing::write_file(dir / "tri.toml", d.text());
  // No csv yet: the error names the toml, the key and the missing csv.
  std::string msg;
  try {
    load_config((dir / "tri.toml").string());
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("tri.toml: [test] drive = \"kinematic\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("tri.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;

  testing::write_file(dir / "tri.csv", kCsv);
  const Config c = load_config((dir / "tri.toml").string());
  EXPECT_EQ(c.drive.table.t.size(), 3u);

  // A malformed csv is reported with its own line, inside the toml's message.
  testing::write_file(dir / "tri.csv", "t,z\n0,0\n0,1\n");
  msg.clear();
  try {
    load_config((dir / "tri.toml").string());
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("tri.csv:3: column 't': time must be strictly increasing"), std::string::npos)
      << msg;
}

TEST(LoadConfig, MissingFile) {
  try {
    load_config("/nonexistent/paa/x.toml");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/paa/x.toml"), std::string::npos);
  }
}

// Every field of a Config, for exact comparison.
std::vector<double> numbers_of(const Config& c) {
  const Device& d = c.device;
  const Geometry& g = d.geometry;
  return {g.bore,
          g.piston_area,
          g.rod_area,
          g.volume_C0,
          g.volume_D0,
          g.stroke,
          d.valve_area,
          d.discharge_coefficient,
          d.friction,
          d.heat_transfer_coefficient,
          d.gas.R,
          d.gas.cv,
          d.gas.cp,
          d.gas.kappa,
          d.ambient.pressure,
          d.ambient.temperature,
          c.initial.pressure_C,
          c.initial.pressure_D,
          c.initial.temperature_C,
          c.initial.temperature_D,
          c.controller.force_ref,
          c.controller.hysteresis,
          c.controller.sample_period,
          c.controller.delay,
          c.drive.sine.amplitude,
          c.drive.sine.frequency,
          static_cast<double>(c.drive.sine.cycles),
          c.drive.triangle.amplitude,
          c.drive.triangle.speed,
          static_cast<double>(c.drive.triangle.cycles),
          c.drive.impact.mass,
          c.drive.impact.speed,
          c.drive.impact.max_time,
          static_cast<double>(c.drive.kind)};
}

TEST(ToToml, RoundTripsExactly) {
  Config c = default_config();
  // Values with no short decimal form, to prove the digits suffice.
  c.device.geometry.bore = 0.1 / 3;
  c.device.geometry.piston_area =
      std::numbers::pi * c.device.geometry.bore * c.device.geometry.bore / 4;
  c.device.geometry.volume_C0 = 1.0 / 3.0 * 1e-3;
  // Large (inside the registry's physical ranges): written as floats, not integers.
  c.device.friction = 9e5;
  c.device.heat_transfer_coefficient = 98765.0;
  c.initial.pressure_D = 0.3e6 + 1e-9;
  c.initial.temperature_D = 300.125;
  c.controller.sample_period = 1e-4;
  c.controller.delay = 2.5e-3;
  c.note = "quote \" backslash \\ tab\t newline\n unicode \xC3\xA9 ctrl \x01";
  for (DriveKind kind : {DriveKind::kSine, DriveKind::kTriangle, DriveKind::kImpact}) {
    c.drive.kind = kind;
    c.drive.sine = SineDrive{0.01 / 3, 7.0 / 3, 3};
    c.drive.triangle = TriangleDrive{0.02 / 3, 0.3, 4};
    c.drive.impact = ImpactDrive{5.5, 4.0 / 3, 0.7};
    if (kind != DriveKind::kSine) c.drive.sine = SineDrive{};
    if (kind != DriveKind::kTriangle) c.drive.triangle = TriangleDrive{};
    if (kind != DriveKind::kImpact) c.drive.impact = ImpactDrive{};
    const std::string text = to_toml(c);
    const Config back = parse_config(text, "round.toml");
    EXPECT_EQ(numbers_of(back), numbers_of(c)) << text;
    EXPECT_EQ(back.note, c.note);
    EXPECT_EQ(to_toml(back), text);
  }
}

TEST(ToToml, TableDriveWritesItsRecording) {
  const fs::path dir = testing::fresh_dir();
  testing::write_file(dir / "rec.csv", kCsv);
  Config c = default_config();
  c.drive.kind = DriveKind::kTable;
  const std::string text = to_toml(c, "rec.csv");
  EXPECT_NE(text.find("drive = \"kinematic\"\nrecording = \"rec.csv\"\n"), std::string::npos)
      << text;
  const Config back = parse_config(text, "other.toml", dir.string());
  EXPECT_EQ(back.drive.kind, DriveKind::kTable);
  EXPECT_EQ(back.drive.table.z, (std::vector<double>{0, 0.01, 0.02}));
  EXPECT_EQ(to_toml(c).find("recording"), std::string::npos);  // none when no path
}

TEST(Device, ValidateFindsTheFirstBrokenRule) {
  Device d;
  EXPECT_EQ(validate(d), "");
  d.geometry.stroke = 0.2;
  EXPECT_NE(validate(d).find("empties chamber C"), std::string::npos) << validate(d);
  d = Device{};
  d.geometry.rod_area = d.geometry.piston_area;
  EXPECT_NE(validate(d).find("rod_area"), std::string::npos);
  d = Device{};
  d.gas.kappa = NAN;
  EXPECT_NE(validate(d).find("kappa"), std::string::npos);
  d = Device{};
  d.discharge_coefficient = 1.5;
  EXPECT_NE(validate(d).find("discharge_coefficient"), std::string::npos);
  d = Device{};
  d.valve_area = 0;  // a sealed gas spring is valid
  EXPECT_EQ(validate(d), "");
}

TEST(Device, ChamberGeometryAddsDeadVolumes) {
  Device d;
  EffectValues e;
  e.set(effect_parameter("dead_volume.volume_C"), 1e-6);
  e.set(effect_parameter("dead_volume.volume_D"), 2e-6);
  const ChamberGeometry g = chamber_geometry(d, e);
  EXPECT_EQ(g.A1, d.geometry.piston_area);
  EXPECT_EQ(g.A2, d.geometry.rod_area);
  EXPECT_EQ(g.AD, d.geometry.piston_area - d.geometry.rod_area);
  EXPECT_EQ(g.VC0, d.geometry.volume_C0 + 1e-6);
  EXPECT_EQ(g.VD0, d.geometry.volume_D0 + 2e-6);
  EXPECT_EQ(g.bore, 0.032);
  // A2 = 7.854e-5 is a 10 mm rod.
  EXPECT_NEAR(g.rod_diameter, 0.01, 1e-6);
  EXPECT_DOUBLE_EQ(std::numbers::pi * g.rod_diameter * g.rod_diameter / 4, g.A2);
}

}  // namespace
// [effects.<id>] tables (issue 10): read strictly from the effect registry, written back by
// to_toml, and refused by name when the id, the parameter or the value is wrong.
TEST(Config, EffectsTablesAreReadFromTheRegistryAndRoundTrip) {
  const Config c = parse_config(
      "[effects.seal_leakage]\nleak_area = 4e-8\n[effects.dead_volume]\nvolume_D = 2e-6\n",
      "a.toml");
  EXPECT_EQ(c.effects[effect_parameter("seal_leakage.leak_area")], 4e-8);
  EXPECT_EQ(c.effects[effect_parameter("dead_volume.volume_D")], 2e-6);
  EXPECT_EQ(c.effects[effect_parameter("dead_volume.volume_C")], 0.0);  // left out: off
  EXPECT_TRUE(c.effects.active(find_effect("seal_leakage")));
  EXPECT_FALSE(c.effects.active(find_effect("valve_delay")));
  const Config back = parse_config(to_toml(c), "back.toml");
  EXPECT_EQ(back.effects, c.effects);
  EXPECT_EQ(parse_config(to_toml(default_config()), "d.toml").effects, EffectValues{});
}

TEST(Config, EffectsTablesRefuseUnknownIdsParametersAndValuesByName) {
  struct Case {
    const char* text;
    const char* words;
  };
  const Case cases[] = {
      {"[effects.seal_leak]\nleak_area = 1e-8\n", "unknown effect"},
      {"[effects.seal_leakage]\nleak = 1e-8\n", "leak"},
      {"[effects.seal_leakage]\nleak_area = -1e-8\n", "[effects.seal_leakage] leak_area"},
      {"[effects]\nseal_leakage = 1e-8\n", "must be a table"},
  };
  for (const Case& c : cases) {
    try {
      parse_config(c.text, "e.toml");
      ADD_FAILURE() << c.text << ": accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("e.toml"), std::string::npos) << what;
      EXPECT_NE(what.find(c.words), std::string::npos) << c.text << ": " << what;
    }
  }
  // A recording describes the nominal device only: no [effects] there.
  const std::string strict =
      error_of("[effects.seal_leakage]\nleak_area = 1e-8\n", /*strict=*/true);
  EXPECT_NE(strict.find("[effects]: unknown table"), std::string::npos) << strict;
}

}  // namespace paa

// The guard for the project's other TOML files (study and problem files): arrays and inline
// tables pass, the inputs that crash toml++ 3.3.0 are refused with file, line and rule.
TEST(CheckTomlText, AllowsArraysAndRefusesWhatCrashesTomlxx) {
  EXPECT_NO_THROW(paa::check_toml_text("[sweep]\nvalues = [1, 2.5, \"a\"]\nt = {a = [1]}\n",
                                       "s.toml", paa::TomlSyntax::kArrays));
  auto message = [](std::string_view text) {
    try {
      paa::check_toml_text(text, "s.toml", paa::TomlSyntax::kArrays);
    } catch (const paa::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string bracket = message("[sweep]\na = [1, 2}\n");
  EXPECT_NE(bracket.find("s.toml:2:"), std::string::npos) << bracket;
  EXPECT_NE(bracket.find("bracket"), std::string::npos) << bracket;
  const std::string ascii = message("[problem]\nmass = 3\xc3\xa9\n");
  EXPECT_NE(ascii.find("s.toml:2:"), std::string::npos) << ascii;
  EXPECT_NE(ascii.find("non-ASCII"), std::string::npos) << ascii;
  EXPECT_NE(message("[[[a]]]\n").find("s.toml:1:"), std::string::npos);
  // Non-ASCII text inside strings, also inside arrays, and in comments is fine.
  EXPECT_NO_THROW(paa::check_toml_text("note = \"\xc3\xa9\" # \xc3\xa9\nv = [\"\xc3\xa9\"]\n",
                                       "s.toml", paa::TomlSyntax::kArrays));
}
