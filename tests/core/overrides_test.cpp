// Tests of core/overrides.h: `--set table.key=value` replaces a value before the strict reader
// reads it, under the file's own rules, and the reader's messages name the override.
#include "core/overrides.h"

#include <gtest/gtest.h>

#include <string>

#include "core/config.h"
#include "core/input_error.h"

namespace paa {
namespace {

std::string error_of(const std::string& text, const std::vector<std::string>& sets) {
  try {
    parse_config(text, "cfg.toml", ".", parse_overrides(sets));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A config file with a device friction of 15 N (the default device) and an impact.
std::string config_text() {
  const std::string text = to_toml(default_config());
  EXPECT_NE(text.find("friction = "), std::string::npos);
  return text;
}

TEST(Overrides, AValueOfTheFileIsReplaced) {
  const Config base = parse_config(config_text(), "cfg.toml");
  const Config c = parse_config(config_text(), "cfg.toml", ".",
                                parse_overrides({"device.friction=20", "test.speed=3.5"}));
  EXPECT_EQ(c.device.friction, 20.0);
  EXPECT_EQ(c.drive.impact.speed, 3.5);
  EXPECT_NE(base.device.friction, 20.0);
  // Everything else is the file's.
  Config expected = base;
  expected.device.friction = 20.0;
  expected.drive.impact.speed = 3.5;
  EXPECT_EQ(to_toml(c), to_toml(expected));
}

TEST(Overrides, TheLastOverrideOfAKeyWins) {
  const Config c = parse_config(config_text(), "cfg.toml", ".",
                                parse_overrides({"device.friction=20", "device.friction=25"}));
  EXPECT_EQ(c.device.friction, 25.0);
}

TEST(Overrides, AnAbsentTableIsCreatedAndReadStrictly) {
  const Config c = parse_config(config_text(), "cfg.toml", ".",
                                parse_overrides({"effects.viscous_friction.damping=200"}));
  EXPECT_EQ(c.effects[effect_parameter("viscous_friction.damping")], 200.0);
}

TEST(Overrides, BadValuesMeetTheFilesRulesAndTheMessageNamesTheOverride) {
  // The physical range of the key, as for a value in the file.
  const std::string negative = error_of(config_text(), {"device.friction=-1"});
  EXPECT_NE(negative.find("cfg.toml (--set device.friction=-1): [device] friction"),
            std::string::npos)
      << negative;
  // An unknown key is unknown, wherever it comes from.
  const std::string unknown = error_of(config_text(), {"device.fricton=1"});
  EXPECT_NE(unknown.find("fricton"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown key"), std::string::npos) << unknown;
  // A bare word is a string: a number key refuses it with the type rule.
  const std::string word = error_of(config_text(), {"device.friction=high"});
  EXPECT_NE(word.find("must be a number"), std::string::npos) << word;
  // A path through a value.
  const std::string through = error_of(config_text(), {"device.friction.x=1"});
  EXPECT_NE(through.find("'device.friction' is a value, not a table"), std::string::npos)
      << through;
}

TEST(Overrides, BadSyntaxIsNamed) {
  auto message = [](const std::string& text) {
    try {
      parse_override(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("device.friction").find("--set device.friction: expected KEY=VALUE"),
            std::string::npos);
  EXPECT_NE(message("friction=1").find("must name a table and a key"), std::string::npos);
  EXPECT_NE(message("device..friction=1").find("bare TOML key"), std::string::npos);
  EXPECT_NE(message("device.friction=").find("the value is empty"), std::string::npos);
  EXPECT_NE(error_of(config_text(), {"device.friction=1 2"}).find("neither a TOML value"),
            std::string::npos);
}

}  // namespace
}  // namespace paa
