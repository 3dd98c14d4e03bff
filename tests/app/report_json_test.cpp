// report_json_test.cpp: the provenance every report carries (app/report_json.h), as JSON for
// machines and as one paragraph for people, holding the same facts.
#include "app/report_json.h"

#include <gtest/gtest.h>

#include "core/config.h"
#include "core/overrides.h"
#include "core/version.h"

namespace paa {
namespace {

TEST(Provenance, TheTextStatesWhatTheJsonHolds) {
  const Config c = parse_config(to_toml(default_config()), "study.toml", ".",
                                parse_overrides({"device.friction=20"}));
  const nlohmann::json j = provenance_json(c, 7ul);
  const std::string text = provenance_text(j);
  EXPECT_NE(text.find(version_line()), std::string::npos) << text;
  EXPECT_NE(text.find("from study.toml (FNV-1a " + j["input_hash"].get<std::string>() + ")"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("--set device.friction=20"), std::string::npos) << text;
  EXPECT_NE(text.find("; seed 7."), std::string::npos) << text;
}

TEST(Provenance, TheBuiltInDefaultHasNoHashAndNoSeedIsNotAZero) {
  const std::string text = provenance_text(provenance_json(default_config()));
  EXPECT_EQ(text.find("FNV-1a"), std::string::npos) << text;
  EXPECT_EQ(text.find("seed"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '.');
}

TEST(Provenance, ASetOfRecordingsIsListedWithTheirHashes) {
  nlohmann::json j = provenance_json(default_config());
  j["input"] = "set/";
  j["recordings"] = {{{"file", "a.csv"}, {"hash", "0123"}}, {{"file", "b.csv"}, {"hash", "4567"}}};
  const std::string text = provenance_text(j);
  EXPECT_NE(text.find("on 2 recordings: a.csv (FNV-1a 0123), b.csv (FNV-1a 4567)"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace paa
