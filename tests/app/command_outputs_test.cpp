// Issue 13 section 3 across the commands, on the built `paa`: the report of each study command
// opens with the provenance paragraph (studies/summary.h provenance_text: the version, the
// commit, the input file's FNV-1a hash when the command reads one, the seed when it draws random
// numbers), and every CSV it writes carries a unit on each column (tests/test_support.h
// csv_columns_without_unit: [-] dimensionless, or an index or a name column by the explicit
// list there). Each case is a small run (seconds) of the command as a user types it.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/process.h"
#include "core/text.h"
#include "core/version.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

// A Latin-hypercube sweep of 4 points: a sweep with a seed.
constexpr const char* kLhsSweep = R"(
[test]
drive = "impact"
mass = 3.0
speed = 4.0

[sweep]
design = "lhs"
samples = 4
seed = 7
rtol = 1e-6

[[sweep.parameter]]
name = "initial.pressure"
min = 3.0e5
max = 6.0e5

[[sweep.parameter]]
name = "device.valve_area"
min = 1.0e-6
max = 4.0e-6
)";

// The default study's device with a global study of the fewest runs the reader allows.
constexpr const char* kSmallSensitivity = R"(
[test]
drive = "impact"
mass = 5.0
speed = 5.0

[sensitivity]
rtol = 1e-8
relative_step = 1e-3

[sensitivity.kinematic]
amplitude = 0.04
frequency = 1.0
cycles = 1

[sensitivity.global]
seed = 5
rtol = 1e-6
morris_trajectories = 2
morris_levels = 2
sobol_samples = 2
bootstrap = 2

[[sensitivity.global.parameter]]
name = "initial.pressure"
min = 4.0e5
max = 7.0e5

[[sensitivity.global.parameter]]
name = "device.friction"
min = 5.0
max = 30.0
)";

struct CommandCase {
  const char* name;               // the test's name
  const char* study;              // the study file's text written to STUDY.toml; nullptr: none
  const char* committed;          // or a committed study file (repository-relative); nullptr: none
  std::vector<std::string> args;  // after `paa`; "STUDY" is the study file, "OUT" the folder
  const char* report;             // the report, relative to OUT
  std::optional<unsigned long> seed;  // the seed the report must name; none: it names none
};

class CommandOutputs : public ::testing::TestWithParam<CommandCase> {};

TEST_P(CommandOutputs, ReportNamesItsProvenanceAndEveryCsvColumnItsUnit) {
  const CommandCase& c = GetParam();
  const std::string paa = std::string(PAA_BINARY_DIR) + "/paa";
  ASSERT_TRUE(fs::exists(paa)) << "no built paa at " << paa;
  const fs::path root = testing::fresh_dir(c.name);
  std::string study;
  if (c.study) {
    study = (root / "study.toml").string();
    testing::write_file(study, c.study);
  } else if (c.committed) {
    study = testing::source_path(c.committed).string();
  }
  const fs::path out = root / "out";
  std::vector<std::string> argv = {paa};
  for (const std::string& a : c.args)
    argv.push_back(a == "STUDY" ? study : a == "OUT" ? out.string() : a);
  const ProcessResult run = run_process(argv);
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const std::string md = testing::read_text(out / c.report);
  const size_t made = md.find("Made by paa " + version_number() + " (commit " + build_commit());
  ASSERT_NE(made, std::string::npos) << md.substr(0, 600);
  const std::string paragraph = md.substr(made, md.find('\n', made) - made);
  if (!study.empty()) {
    EXPECT_NE(paragraph.find(study + " (FNV-1a " + text_hash(testing::read_text(study)) + ")"),
              std::string::npos)
        << paragraph;
  }
  if (c.seed) {
    EXPECT_NE(paragraph.find("; seed " + std::to_string(*c.seed) + "."), std::string::npos)
        << paragraph;
  } else {
    EXPECT_EQ(paragraph.find("seed"), std::string::npos) << paragraph;
  }
  EXPECT_EQ(testing::csv_columns_without_unit(out), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(
    Issue13, CommandOutputs,
    ::testing::Values(
        CommandCase{
            "sweep_lhs", kLhsSweep, nullptr, {"sweep", "STUDY", "--out", "OUT"}, "summary.md", 7},
        CommandCase{"thresholds",
                    nullptr,
                    "studies/thresholds_default.toml",
                    {"thresholds", "STUDY", "--out", "OUT"},
                    "thresholds.md",
                    std::nullopt},
        CommandCase{"sensitivity",
                    kSmallSensitivity,
                    nullptr,
                    {"sensitivity", "STUDY", "--out", "OUT"},
                    "sensitivity.md",
                    5},
        CommandCase{"diagnosis_proof",
                    nullptr,
                    nullptr,
                    {"diagnosis-proof", "--effects", "none", "--seed", "3", "--out", "OUT"},
                    "proof.md",
                    3},
        CommandCase{"diagnosis_fdr",
                    nullptr,
                    nullptr,
                    {"diagnosis-fdr", "--sets", "1", "--seed", "2", "--out", "OUT"},
                    "fdr.md",
                    2}),
    [](const ::testing::TestParamInfo<CommandCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace paa
