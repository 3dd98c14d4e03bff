// recording_test.cpp: RECORDINGS.md format v1 (core/recording.h): the csv rules, strict
// recording tomls, recording sets and the write/load round trip.
#include "core/recording.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

// RECORDINGS.md's NAME.toml example, every key written.
const char* kToml = R"([device]
bore = 0.032
piston_area = 8.042e-4
rod_area = 7.854e-5
volume_C0 = 9.402e-5
volume_D0 = 1.165e-5
stroke = 0.1
valve_area = 3.0e-6
discharge_coefficient = 0.6
friction = 15.0
heat_transfer_coefficient = 20.0

[gas]
R = 296.8
cv = 743.0
cp = 1039.0
kappa = 1.4

[ambient]
pressure = 100e3
temperature = 292.0

[initial]
pressure = 0.5e6
temperature = 292.0

[controller]
force_ref = 300.0
hysteresis = 10.0
sample_period = 0.0
delay = 0.0

[test]
drive = "kinematic"
note = "free text"
)";

const char* kCsv =
    "t,z,F,p_C,p_D,T_C,T_D,valve\n"
    "0,0,10,5e5,5e5,292,292,0\n"
    "0.01,0.001,20,5.1e5,4.9e5,293,291,0\n"
    "0.02,0.002,30,5.2e5,4.8e5,294,290,1\n";

Recording parse(const std::string& text, const std::string& source = "a.csv") {
  Recording r;
  parse_recording_csv(text, source, &r);
  return r;
}

std::string csv_error(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordingCsv, ParsesEveryChannel) {
  const Recording r = parse(kCsv);
  EXPECT_EQ(r.t, (std::vector<double>{0, 0.01, 0.02}));
  EXPECT_EQ(r.z, (std::vector<double>{0, 0.001, 0.002}));
  for (const std::string& name : recording_channel_names()) EXPECT_TRUE(r.has(name)) << name;
  EXPECT_EQ(r.channels.at("F").value, (std::vector<double>{10, 20, 30}));
  EXPECT_EQ(r.channels.at("p_C").value, (std::vector<double>{5e5, 5.1e5, 5.2e5}));
  EXPECT_EQ(r.channels.at("T_D").value, (std::vector<double>{292, 291, 290}));
  EXPECT_EQ(r.channels.at("valve").value, (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(r.channels.at("valve").t, r.t);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(RecordingCsv, RecordingChannelNamesInSpecOrder) {
  EXPECT_EQ(recording_channel_names(),
            (std::vector<std::string>{"F", "p_C", "p_D", "T_C", "T_D", "valve"}));
}

TEST(RecordingCsv, MissingSamplesAreAbsentPerChannel) {
  const Recording r = parse(
      "t,z,F,p_C,T_C\n"
      "0,0,1,5e5,\n"
      "0.1,0.1,,5e5,\n"
      "0.2,0.2,3,,293\n"
      "0.3,0.3,,,\n");
  EXPECT_EQ(r.t.size(), 4u);
  EXPECT_EQ(r.z.size(), 4u);
  EXPECT_EQ(r.channels.at("F").t, (std::vector<double>{0, 0.2}));
  EXPECT_EQ(r.channels.at("F").value, (std::vector<double>{1, 3}));
  EXPECT_EQ(r.channels.at("p_C").t, (std::vector<double>{0, 0.1}));
  EXPECT_EQ(r.channels.at("T_C").t, (std::vector<double>{0.2}));
  EXPECT_FALSE(r.has("p_D"));
}

TEST(RecordingCsv, ColumnWithoutSamplesIsDroppedWithAWarning) {
  const Recording r = parse("t,z,F\n0,0,\n1,1,\n");
  EXPECT_FALSE(r.has("F"));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("'F'"), std::string::npos);
}

TEST(RecordingCsv, UnevenSamplingAnyColumnOrderCrlfAndSpaces) {
  const Recording r = parse(" z , t ,F\r\n0,0,1\r\n0.5,1e-3,2\r\n0.25,0.5,3\r\n\r\n\n");
  EXPECT_EQ(r.t, (std::vector<double>{0, 1e-3, 0.5}));
  EXPECT_EQ(r.z, (std::vector<double>{0, 0.5, 0.25}));
  EXPECT_EQ(r.channels.at("F").t, r.t);
}

TEST(RecordingCsv, UnknownColumnIsIgnoredWithAWarningNamingFileAndColumn) {
  const Recording r = parse("t,z,humidity,F\n0,0,abc,1\n1,1,x,2\n", "bench.csv");
  EXPECT_EQ(r.channels.size(), 1u);
  EXPECT_TRUE(r.has("F"));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("bench.csv"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("'humidity'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("ignored"), std::string::npos) << r.warnings[0];
}

// A csv that breaks one rule, and words its message must hold.
struct CsvCase {
  std::string text;
  std::vector<std::string> words;
};

TEST(RecordingCsv, EveryRuleNamesFileLineAndRule) {
  const std::vector<CsvCase> cases = {
      {"t,z\n0,0\n0.1,0\n0.1,0\n", {"a.csv:4:", "'t'", "strictly increasing", "(0.1 <= 0.1)"}},
      {"t,z\n0,0\n0.2,0\n0.1,0\n", {"a.csv:4:", "strictly increasing"}},
      {"t,z\n0,0\n0.1,nan\n", {"a.csv:3:", "'z'", "'nan'", "not a finite number"}},
      {"t,z\n0,0\ninf,0\n", {"a.csv:3:", "'t'", "'inf'", "not a finite number"}},
      {"t,z,F\n0,0,1\n1,0,-infinity\n", {"a.csv:3:", "'F'", "not a finite number"}},
      {"t,z,F\n0,0,1\n1,0,abc\n", {"a.csv:3:", "'F'", "'abc'", "not a number"}},
      {"t,z,F\n0,0,1\n1,0,1.5x\n", {"a.csv:3:", "'1.5x'", "not a number"}},
      {"t,z,F\n0,0,1\n1,0,1 2\n", {"a.csv:3:", "not a number"}},
      {"t,z,F\n0,0,1\n1,0,0x10\n", {"a.csv:3:", "not a number"}},
      {"t,z,F\n0,0,1\n1,0,\"1\"\n", {"a.csv:3:", "not a number"}},
      {"t,z,F\n0,0,1\n1,0,1e999\n", {"a.csv:3:", "'F'", "out of the range"}},
      {"t,z,F\n0,0,1\n1,0\n", {"a.csv:3:", "2 cells", "header has 3"}},
      {"t,z\n0,0\n1,0,5\n", {"a.csv:3:", "3 cells", "header has 2"}},
      {"t,z,valve\n0,0,0\n1,0,0.5\n", {"a.csv:3:", "'valve'", "must be 0 or 1"}},
      {"t,z,valve\n0,0,2\n1,0,0\n", {"a.csv:2:", "must be 0 or 1"}},
      {"t,F\n0,0\n1,0\n", {"a.csv:1:", "'z'", "missing"}},
      {"z,F\n0,0\n1,0\n", {"a.csv:1:", "'t'", "missing"}},
      {"t,z\n0,0\n1,\n", {"a.csv:3:", "'z'", "required in every row"}},
      {"t,z\n0,0\n,1\n", {"a.csv:3:", "'t'", "required in every row"}},
      {"t,z,z\n0,0,0\n1,0,0\n", {"a.csv:1:", "'z'", "appears twice"}},
      {"t,z,foo,foo\n0,0,0,0\n1,0,0,0\n", {"a.csv:1:", "'foo'", "appears twice"}},
      {"t,z,\n0,0,0\n1,0,0\n", {"a.csv:1:", "column 3", "empty column name"}},
      {"t,z\n0,0\n\n1,0\n", {"a.csv:3:", "empty line"}},
      {"t,z\n0,0\n", {"a.csv", "1 data row", "at least 2"}},
      {"t,z\n", {"a.csv", "0 data row", "at least 2"}},
      {"", {"a.csv:1:", "empty file"}},
      {"\n\n", {"a.csv:1:", "empty file"}},
      {"t,z,p_C\n0,0,5e5\n1,0,0\n", {"a.csv:3:", "'p_C'", "must be > 0"}},
      {"t,z,p_D\n0,0,-1\n1,0,5e5\n", {"a.csv:2:", "'p_D'", "must be > 0"}},
      {"t,z,T_C\n0,0,0\n1,0,290\n", {"a.csv:2:", "'T_C'", "must be > 0"}},
      {"t,z,T_D\n0,0,290\n1,0,-290\n", {"a.csv:3:", "'T_D'", "must be > 0"}},
      {"t,z\n0,0\n1,+-1\n", {"a.csv:3:", "not a number"}},
  };
  for (const CsvCase& c : cases) {
    const std::string msg = csv_error(c.text);
    SCOPED_TRACE(c.text + " -> " + msg);
    ASSERT_FALSE(msg.empty());
    for (const std::string& w : c.words) EXPECT_NE(msg.find(w), std::string::npos) << w;
  }
}

TEST(RecordingCsv, CLocaleNumbersAccepted) {
  const Recording r = parse("t,z\n-1,+0.5\n1e-3,-2.5E-2\n2,.5\n");
  EXPECT_EQ(r.t, (std::vector<double>{-1, 1e-3, 2}));
  EXPECT_EQ(r.z, (std::vector<double>{0.5, -2.5e-2, 0.5}));
}

TEST(RecordingCsv, FailureLeavesTheOutputUntouched) {
  Recording r = parse(kCsv);
  EXPECT_THROW(parse_recording_csv("t,z\n0,0\n0,0\n", "b.csv", &r), InputError);
  EXPECT_EQ(r.t.size(), 3u);
  EXPECT_EQ(r.channels.size(), 6u);
}

TEST(LoadRecording, ByCsvTomlOrStem) {
  const fs::path dir = testing::fresh_dir();
  testing::write_file(dir / "tri_300N.csv", kCsv);
  testing::write_file(dir / "tri_300N.toml", kToml);
  for (const char* suffix : {".csv", ".toml", ""}) {
    const Recording r = load_recording((dir / (std::string("tri_300N") + suffix)).string());
    EXPECT_EQ(r.name, "tri_300N");
    EXPECT_EQ(r.csv_path, (dir / "tri_300N.csv").string());
    EXPECT_EQ(r.toml_path, (dir / "tri_300N.toml").string());
    EXPECT_EQ(r.t.size(), 3u);
    EXPECT_EQ(r.channels.size(), 6u);
    EXPECT_TRUE(r.has_initial_temperature);
    EXPECT_EQ(r.config.drive.kind, DriveKind::kTable);
    EXPECT_EQ(r.config.drive.table.t, r.t);
    EXPECT_EQ(r.config.drive.table.z, r.z);
    EXPECT_EQ(r.config.drive.table.source, r.csv_path);
    EXPECT_EQ(r.config.controller.force_ref, 300.0);
    EXPECT_EQ(r.config.note, "free text");
  }
}

// --set on a recording set (paa diagnose --set): the value replaces the toml's, meets the same
// rules, and is recorded; a key the toml cannot have is refused naming the override.
TEST(LoadRecording, OverridesApplyToEveryTomlOfTheSetAndAreRecorded) {
  const fs::path dir = testing::fresh_dir();
  for (const char* name : {"a", "b"}) {
    testing::write_file(dir / (std::string(name) + ".csv"), kCsv);
    testing::write_file(dir / (std::string(name) + ".toml"), kToml);
  }
  const std::vector<Recording> set =
      load_recording_set(dir.string(), parse_overrides({"device.friction=18"}));
  ASSERT_EQ(set.size(), 2u);
  for (const Recording& r : set) {
    EXPECT_EQ(r.config.device.friction, 18.0);
    EXPECT_EQ(r.config.overrides, std::vector<std::string>{"device.friction=18"});
  }
  EXPECT_EQ(load_recording_set(dir.string()).front().config.device.friction, 15.0);
  for (const char* bad : {"device.friction=-1", "device.no_such_key=1"}) {
    try {
      load_recording_set(dir.string(), parse_overrides({bad}));
      ADD_FAILURE() << bad << ": no exception";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--set"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("a.toml"), std::string::npos) << e.what();
    }
  }
}

TEST(LoadRecording, MissingHalfIsNamed) {
  const fs::path dir = testing::fresh_dir();
  testing::write_file(dir / "a.csv", kCsv);
  try {
    load_recording((dir / "a.csv").string());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.toml: missing"), std::string::npos) << e.what();
  }
  fs::remove(dir / "a.csv");
  testing::write_file(dir / "a.toml", kToml);
  try {
    load_recording((dir / "a").string());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.csv: missing"), std::string::npos) << e.what();
  }
}

TEST(LoadRecording, TomlIsStrict) {
  const fs::path dir = testing::fresh_dir();
  testing::write_file(dir / "a.csv", kCsv);
  std::string toml = kToml;
  toml.replace(toml.find("friction = 15.0\n"), 16, "");
  testing::write_file(dir / "a.toml", toml);
  try {
    load_recording((dir / "a").string());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.toml: [device] friction: missing"), std::string::npos)
        << e.what();
  }
  toml = kToml;
  toml.replace(toml.find("[ambient]"), 9, "[ambiant]");
  testing::write_file(dir / "a.toml", toml);
  EXPECT_THROW(load_recording((dir / "a").string()), InputError);
}

TEST(LoadRecording, CsvErrorIsARecordingError) {
  const fs::path dir = testing::fresh_dir();
  testing::write_file(dir / "a.csv", "t,z\n0,0\n1,nan\n");
  testing::write_file(dir / "a.toml", kToml);
  try {
    load_recording((dir / "a").string());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.csv:3:"), std::string::npos) << e.what();
  }
}

TEST(LoadRecordingSet, SortedByName) {
  const fs::path dir = testing::fresh_dir();
  for (const char* name : {"sine_2Hz", "impact", "tri_300N"}) {
    testing::write_file(dir / (std::string(name) + ".csv"), kCsv);
    testing::write_file(dir / (std::string(name) + ".toml"), kToml);
  }
  testing::write_file(dir / "report.json", "{}");  // other files are not part of the set
  const std::vector<Recording> set = load_recording_set(dir.string());
  ASSERT_EQ(set.size(), 3u);
  EXPECT_EQ(set[0].name, "impact");
  EXPECT_EQ(set[1].name, "sine_2Hz");
  EXPECT_EQ(set[2].name, "tri_300N");
}

TEST(LoadRecordingSet, OrphansAndEmptyFolderAreErrors) {
  const fs::path dir = testing::fresh_dir();
  EXPECT_THROW(load_recording_set(dir.string()), InputError);  // none
  testing::write_file(dir / "a.csv", kCsv);
  testing::write_file(dir / "a.toml", kToml);
  testing::write_file(dir / "b.csv", kCsv);
  try {
    load_recording_set(dir.string());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.csv: orphan"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("b.toml is missing"), std::string::npos) << e.what();
  }
  fs::remove(dir / "b.csv");
  testing::write_file(dir / "c.toml", kToml);
  try {
    load_recording_set(dir.string());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.toml: orphan"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_recording_set((dir / "nope").string()), InputError);
}

TEST(WriteRecording, RoundTripsThroughLoadRecording) {
  const fs::path dir = testing::fresh_dir();
  Recording r;
  r.name = "written";
  r.t = {0.0, 0.1 / 3, 0.05, 0.0625, 1.0 / 7};  // uneven, no short decimal form
  r.z = {0.0, 0.001, 0.0025, 0.003, 0.0015};
  r.channels["F"] = Channel{{0.0, 0.05, 1.0 / 7}, {12.5, -3.25, 100.125}};
  r.channels["p_C"] = Channel{r.t, {5e5, 5.1e5, 5.2e5, 5.3e5, 5.05e5}};
  r.channels["valve"] = Channel{{0.1 / 3, 0.0625}, {1, 0}};
  r.config = default_config();
  r.config.controller.force_ref = 250.0;
  r.config.initial.pressure_D = 0.3e6;
  r.config.note = "written by the test";

  write_recording(r, (dir / "out").string());
  EXPECT_TRUE(fs::exists(dir / "out" / "written.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "written.toml"));
  for (const auto& e : fs::directory_iterator(dir / "out")) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  }

  const Recording back = load_recording((dir / "out" / "written").string());
  EXPECT_EQ(back.t, r.t);  // times are exact
  ASSERT_EQ(back.z.size(), r.z.size());
  for (size_t i = 0; i < r.z.size(); ++i) EXPECT_DOUBLE_EQ(back.z[i], r.z[i]);
  ASSERT_EQ(back.channels.size(), 3u);
  for (const auto& [name, ch] : r.channels) {
    ASSERT_TRUE(back.has(name)) << name;
    EXPECT_EQ(back.channels.at(name).t, ch.t) << name;
    EXPECT_EQ(back.channels.at(name).value, ch.value) << name;  // exact in 10 digits here
  }
  EXPECT_EQ(back.config.controller.force_ref, 250.0);
  EXPECT_EQ(back.config.initial.pressure_D, 0.3e6);
  EXPECT_EQ(back.config.note, "written by the test");
  EXPECT_EQ(back.config.device.geometry.volume_C0, r.config.device.geometry.volume_C0);
  EXPECT_EQ(back.config.drive.kind, DriveKind::kTable);
  EXPECT_TRUE(back.warnings.empty());

  // Columns in RECORDINGS.md order, missing samples as empty cells.
  std::ifstream in(dir / "out" / "written.csv");
  std::string header, row1, row2;
  std::getline(in, header);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_EQ(header, "t,z,F,p_C,valve");
  EXPECT_EQ(row1, "0,0,12.5,500000,");
  EXPECT_EQ(row2.substr(row2.find(',')), ",0.001,,510000,1");
}

TEST(WriteRecording, RejectsAChannelSampleOffTheRows) {
  const fs::path dir = testing::fresh_dir();
  Recording r;
  r.name = "bad";
  r.t = {0, 1};
  r.z = {0, 0};
  r.channels["F"] = Channel{{0.5}, {1}};
  r.config = default_config();
  EXPECT_THROW(write_recording(r, dir.string()), InputError);
  EXPECT_FALSE(fs::exists(dir / "bad.csv"));
}

// ---- A recording that contradicts its own toml (or physics) is named as such, before any fit.

// The message load_recording throws for the pair (kToml with `toml_edit` applied, `csv`).
std::string consistency_error(const std::string& csv, const std::string& from = "",
                              const std::string& to = "") {
  const fs::path dir = testing::fresh_dir();
  std::string toml = kToml;
  if (!from.empty()) toml.replace(toml.find(from), from.size(), to);
  testing::write_file(dir / "rec.csv", csv);
  testing::write_file(dir / "rec.toml", toml);
  try {
    load_recording((dir / "rec").string());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// 1 kHz rows of a slow ramp at rest pressure (the toml's 0.5 MPa, 292 K): consistent.
std::string ramp_csv(double t_scale = 1.0, double z_scale = 1.0, double p_scale = 1.0,
                     double T_offset = 0.0, bool valve = false) {
  std::string csv = std::string("t,z,p_C,p_D,T_C,T_D") + (valve ? ",valve" : "") + "\n";
  for (int i = 0; i < 200; ++i) {
    const double t = 1e-3 * i;
    csv += fmt::format("{},{},{},{},{},{}{}\n", t * t_scale, 0.05 * t * z_scale, 5e5 * p_scale,
                       5e5 * p_scale, 292.0 + T_offset, 292.0 + T_offset, valve ? ",0" : "");
  }
  return csv;
}

TEST(RecordingConsistency, AConsistentRecordingLoads) {
  EXPECT_EQ(consistency_error(ramp_csv()), "");
  EXPECT_EQ(consistency_error(ramp_csv(1, 1, 1, 0, true)), "");  // a valve column, a valve
}

TEST(RecordingConsistency, TomlPressureAgainstTheFirstSamples) {
  // The issue's case: toml 0.3 MPa, csv starting at 0.5 MPa.
  const std::string msg = consistency_error(ramp_csv(), "pressure = 0.5e6", "pressure = 0.3e6");
  EXPECT_NE(msg.find("rec.toml: [initial] pressure (chamber C) = 300000 Pa"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("column 'p_C'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("starts at 500000 Pa"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not describe this csv's first row"), std::string::npos) << msg;
  // Within the stated tolerance (10 kPa or 10 %): accepted.
  EXPECT_EQ(consistency_error(ramp_csv(), "pressure = 0.5e6", "pressure = 0.46e6"), "");
}

TEST(RecordingConsistency, UnitMistakesInTheCsvAreNamed) {
  const std::string bar = consistency_error(ramp_csv(1, 1, 1e-5));
  EXPECT_NE(bar.find("rec.csv: column 'p_C'"), std::string::npos) << bar;
  EXPECT_NE(bar.find("was it given in bar (5 bar = 500000 Pa)"), std::string::npos) << bar;
  const std::string celsius = consistency_error(ramp_csv(1, 1, 1, -273.15));
  EXPECT_NE(celsius.find("column 'T_C'"), std::string::npos) << celsius;
  EXPECT_NE(celsius.find("degrees Celsius"), std::string::npos) << celsius;
  const std::string ms = consistency_error(ramp_csv(1000));
  EXPECT_NE(ms.find("rec.csv: column 't'"), std::string::npos) << ms;
  EXPECT_NE(ms.find("was t given in ms"), std::string::npos) << ms;
  const std::string mm = consistency_error(ramp_csv(1, 1000));
  EXPECT_NE(mm.find("rec.csv: column 'z'"), std::string::npos) << mm;
  EXPECT_NE(mm.find("was z given in mm?"), std::string::npos) << mm;
}

TEST(RecordingConsistency, TomlUnitMistakesAreNamed) {
  const std::string bar = consistency_error(ramp_csv(), "pressure = 0.5e6", "pressure = 5");
  EXPECT_NE(bar.find("rec.toml:"), std::string::npos) << bar;
  EXPECT_NE(bar.find("[initial] pressure = 5"), std::string::npos) << bar;
  EXPECT_NE(bar.find("bar (5 bar = 500000 Pa)"), std::string::npos) << bar;
  const std::string stroke = consistency_error(ramp_csv(), "stroke = 0.1", "stroke = 0.001");
  EXPECT_NE(stroke.find("column 'z'"), std::string::npos) << stroke;
}

TEST(RecordingConsistency, ValveColumnWithoutAValve) {
  const std::string msg =
      consistency_error(ramp_csv(1, 1, 1, 0, true), "valve_area = 3.0e-6", "valve_area = 0");
  EXPECT_NE(msg.find("rec.csv: column 'valve'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("valve_area = 0"), std::string::npos) << msg;
}

TEST(RecordingConsistency, SemicolonAndTabSeparatedFilesAreNamed) {
  EXPECT_NE(csv_error("t;z;F\n0;0;1\n0,1;0,01;2\n").find("separated by semicolons"),
            std::string::npos);
  EXPECT_NE(csv_error("t\tz\n0\t0\n1\t1\n").find("separated by tabs"), std::string::npos);
}

// The real recording of the shared data (/work/shared/data/mbari, beside the source tree): a
// gas spring without a valve (valve_area = 0) whose relay threshold force_ref = 1e9 N no force
// reaches. Its set is read and consistency-checked without error, and the controller values,
// which act on no valve, give no plausibility warning.
TEST(LoadRecordingSet, TheRealMbariRecordingLoads) {
  const std::filesystem::path dir =
      std::filesystem::path(PAA_SOURCE_DIR).parent_path() / "shared" / "data" / "mbari";
  if (!std::filesystem::is_directory(dir)) {
    GTEST_SKIP() << "no shared data at " << dir.string() << " (outside the lab's machine)";
  }
  std::vector<Recording> set;
  ASSERT_NO_THROW(set = load_recording_set(dir.string()));
  ASSERT_EQ(set.size(), 1u);
  const Recording& r = set.front();
  EXPECT_EQ(r.name, "FrictionIDMovesWithBiasCurr");
  EXPECT_EQ(r.config.device.valve_area, 0.0);
  EXPECT_EQ(r.config.controller.force_ref, 1e9);
  EXPECT_GT(r.t.size(), 10000u);
  EXPECT_TRUE(r.has("p_C") && r.has("p_D"));
  for (const std::string& w : r.config.warnings)
    EXPECT_EQ(w.find("[controller]"), std::string::npos) << w;
  std::vector<std::string> warnings;
  EXPECT_NO_THROW(check_recording_consistency(r, &warnings));
}

}  // namespace
}  // namespace paa
