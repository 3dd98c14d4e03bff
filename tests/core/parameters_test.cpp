// parameters_test.cpp: the parameter registry (core/parameters.h): every config key once, its
// accessor, its ranges and the probable unit in the messages.
#include "core/parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "core/config.h"

namespace paa {
namespace {

Config with_drive(DriveKind kind) {
  Config c = default_config();
  c.drive.kind = kind;
  return c;
}

TEST(ParameterRegistry, EveryKeyOfEveryConfigTableOnce) {
  std::set<std::string> keys;
  for (const ParameterSpec& p : parameter_registry()) {
    EXPECT_TRUE(keys.insert(p.key).second) << p.key << " twice";
    EXPECT_TRUE(p.effect_parameter >= 0 || p.getter != nullptr || p.ref != nullptr) << p.key;
  }
  // Every numeric key to_toml writes (the config tables as the reader knows them) is registered.
  for (DriveKind kind : {DriveKind::kSine, DriveKind::kTriangle, DriveKind::kImpact}) {
    const std::string text = to_toml(with_drive(kind));
    std::string table;
    for (size_t start = 0; start < text.size();) {
      size_t end = text.find('\n', start);
      const std::string line = text.substr(start, end - start);
      start = end + 1;
      if (line.empty()) continue;
      if (line.front() == '[') {
        table = line.substr(1, line.size() - 2);
        continue;
      }
      const std::string key = line.substr(0, line.find(' '));
      if (key == "drive" || key == "note" || key == "recording") continue;
      EXPECT_TRUE(keys.count(table + "." + key)) << table << "." << key << " not registered";
    }
  }
}

TEST(ParameterRegistry, SetThenGetRoundTripsOnTheDrivesThatHaveTheKey) {
  for (const ParameterSpec& p : parameter_registry()) {
    if (!p.settable()) continue;
    for (DriveKind kind : {DriveKind::kSine, DriveKind::kTriangle, DriveKind::kImpact}) {
      Config c = with_drive(kind);
      if (!p.applies_to(c)) {
        EXPECT_THROW(p.get(c), InputError) << p.key;
        continue;
      }
      const double v = p.get(c) == 0.0 ? 1e-3 : 1.01 * p.get(c);
      p.set(&c, v);
      EXPECT_EQ(p.get(c), v) << p.key;
    }
  }
  // Aliases set both chambers; the bore sets the piston area it implies.
  Config c = default_config();
  find_parameter("initial.pressure")->set(&c, 3e5);
  EXPECT_EQ(c.initial.pressure_D, 3e5);
  find_parameter("device.bore")->set(&c, 0.04);
  EXPECT_DOUBLE_EQ(c.device.geometry.piston_area, M_PI * 0.04 * 0.04 / 4);
}

TEST(ParameterRegistry, TheDefaultDeviceIsPhysicalAndPlausible) {
  for (DriveKind kind : {DriveKind::kSine, DriveKind::kTriangle, DriveKind::kImpact}) {
    const PhysicsCheck check = check_physics(with_drive(kind));
    EXPECT_TRUE(check.errors.empty()) << check.errors.front().text();
    EXPECT_TRUE(check.warnings.empty()) << check.warnings.front().text();
  }
}

TEST(ParameterRegistry, ValuesNoAbsorberHasAreRefusedWithTheProbableUnit) {
  struct Case {
    const char* key;
    double value;
    const char* words;
  };
  const Case cases[] = {
      {"initial.pressure", 5.0, "must be >= 1000 Pa"},
      {"initial.pressure", 5.0, "was it given in bar (5 bar = 500000 Pa)"},
      {"initial.pressure", 500.0, "kPa (500 kPa = 500000 Pa)"},
      {"initial.temperature", 20.0, "degrees Celsius (20 degrees Celsius = 293.15 K)"},
      {"ambient.temperature", 19.0, "degrees Celsius"},
      {"device.bore", 32.0, "mm (32 mm = 0.032 m)"},
      {"device.volume_C0", 94.0, "must be <= 1 m^3"},
      {"gas.R", 0.2968, "kJ/(kg K)"},
      // The values that hung the kernel (issue 8, item 2): every one is refused.
      {"test.speed", 5e-324, "must be >= 0.001 m/s"},
      {"device.stroke", 5e-324, "must be >= 0.0001 m"},
      {"initial.temperature", 1e308, "must be <= 1000 K"},
      {"ambient.temperature", 1e308, "must be <= 1000 K"},
      {"gas.R", 1e308, "must be <= 5000 J/(kg K)"},
      {"device.bore", 1e308, "must be <= 1 m"},
      {"device.volume_C0", 1e308, "must be <= 1 m^3"},
      {"initial.pressure", 1e-308, "must be >= 1000 Pa"},
      {"test.mass", 5e-324, "must be >= 0.001 kg"},
      {"test.mass", 1e200, "must be <= 100000 kg"},
      {"gas.kappa", 1.0, "must be > 1"},
      {"device.discharge_coefficient", 0.0, "must be > 0"},
      {"device.friction", -1.0, "must be >= 0 N"},
      {"device.friction", std::numeric_limits<double>::quiet_NaN(), "finite"},
      {"test.frequency", std::numeric_limits<double>::infinity(), "must be <= 1000 Hz"},
  };
  for (const Case& c : cases) {
    const ParameterSpec* p = find_parameter(c.key);
    ASSERT_NE(p, nullptr) << c.key;
    const std::string rule = physical_rule(*p, c.value);
    EXPECT_NE(rule.find(c.words), std::string::npos) << c.key << " = " << c.value << ": " << rule;
  }
  EXPECT_EQ(physical_rule(*find_parameter("device.valve_area"), 0.0), "");  // sealed device
  EXPECT_EQ(plausibility_warning(*find_parameter("device.valve_area"), 0.0), "");
}

TEST(ParameterRegistry, ImplausibleButPossibleValuesAreWarnings) {
  const ParameterSpec& p = *find_parameter("initial.pressure");
  EXPECT_EQ(physical_rule(p, 2e4), "");
  EXPECT_NE(plausibility_warning(p, 2e4).find("outside the plausible range"), std::string::npos);
  Config c = default_config();
  c.initial.pressure_C = c.initial.pressure_D = 0.8e5;  // below ambient
  c.device.valve_area = 1e-3;                           // above the piston area
  const PhysicsCheck check = check_physics(c);
  EXPECT_TRUE(check.ok());
  std::set<std::string> keys;
  for (const PhysicsIssue& w : check.warnings) keys.insert(w.key);
  EXPECT_TRUE(keys.count("initial.pressure"));
  EXPECT_TRUE(keys.count("device.valve_area"));
}

// A relay threshold or hysteresis no force reaches is a valve that never opens: any finite
// value >= 0 is physical; a large one is a warning, and none at all without a valve.
TEST(ParameterRegistry, RelayThresholdsHaveNoUpperBound) {
  for (const char* key : {"controller.force_ref", "controller.hysteresis"}) {
    const ParameterSpec& p = *find_parameter(key);
    EXPECT_EQ(physical_rule(p, 1e9), "") << key;
    EXPECT_EQ(physical_rule(p, 1e300), "") << key;
    EXPECT_NE(physical_rule(p, -1.0).find("must be >= 0"), std::string::npos) << key;
    EXPECT_NE(physical_rule(p, std::numeric_limits<double>::infinity()).find("finite"),
              std::string::npos)
        << key;
    Config c = default_config();
    EXPECT_NE(plausibility_warning(p, 1e9, &c.device), "") << key;
    c.device.valve_area = 0.0;
    EXPECT_EQ(plausibility_warning(p, 1e9, &c.device), "") << key;
  }
  Config sealed = default_config();
  sealed.device.valve_area = 0.0;
  sealed.controller.force_ref = 1e9;
  sealed.controller.hysteresis = 1e8;
  sealed.controller.delay = 5.0;
  const PhysicsCheck check = check_physics(sealed);
  EXPECT_TRUE(check.ok());
  for (const PhysicsIssue& w : check.warnings)
    EXPECT_NE(w.key.rfind("controller.", 0), 0u) << w.key << ": " << w.rule;
}

TEST(ParameterRegistry, CrossRulesAreErrorsNamingBothKeys) {
  Config c = default_config();
  c.device.geometry.rod_area = c.device.geometry.piston_area;
  PhysicsCheck check = check_physics(c);
  ASSERT_FALSE(check.ok());
  EXPECT_EQ(check.errors.front().key, "device.rod_area");
  EXPECT_NE(check.errors.front().text().find("must be < piston_area"), std::string::npos);
  c = default_config();
  c.device.geometry.stroke = 0.2;
  check = check_physics(c);
  ASSERT_FALSE(check.ok());
  EXPECT_NE(check.errors.front().text().find("empties chamber C"), std::string::npos);
}

}  // namespace
}  // namespace paa
