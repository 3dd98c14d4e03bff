// Tests of app/cli_checks.h: the one exit-code rule of `paa`.
#include "app/cli_checks.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/process.h"

namespace paa {
namespace {

// The codes are the documented numbers, and the rule `paa --help` prints names each of them.
TEST(ExitCodeRule, OneRuleForEveryCommand) {
  EXPECT_EQ(exit_code(ExitCode::kDone), 0);
  EXPECT_EQ(exit_code(ExitCode::kRefused), 1);
  EXPECT_EQ(exit_code(ExitCode::kRunFailed), 2);
  EXPECT_EQ(exit_code(ExitCode::kNegative), 3);
  const std::string rule = kExitCodeRule;
  for (const char* words : {"0 done", "1 bad input", "2 a simulation failed", "3 done, but",
                            "no feasible design", "bottomed out"})
    EXPECT_NE(rule.find(words), std::string::npos) << words;
}

// `paa --help` states the rule (and exits 0); a refused flag is exit code 1.
TEST(ExitCodeRule, PaaHelpStatesItAndABadFlagIsRefused) {
  const std::string paa = std::string(PAA_BINARY_DIR) + "/paa";
  if (!std::filesystem::exists(paa)) GTEST_SKIP() << "no built paa at " << paa;
  const ProcessResult help = run_process({paa, "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("Exit codes (every command)"), std::string::npos) << help.output;
  const ProcessResult bad = run_process({paa, "simulate", "--no-such-flag"});
  EXPECT_EQ(bad.exit_code, 1);
}

// Every command's --help ends with its exit codes and shows its default output folder, which is
// never inside results/ (issue 13 section 3).
TEST(ExitCodeRule, EveryCommandsHelpStatesItsExitCodesAndAnOutputFolderOutsideResults) {
  const std::string paa = std::string(PAA_BINARY_DIR) + "/paa";
  if (!std::filesystem::exists(paa)) GTEST_SKIP() << "no built paa at " << paa;
  for (const char* command :
       {"simulate", "optimize", "paper", "sweep", "thresholds", "sensitivity", "diagnose",
        "diagnosis-proof", "diagnosis-fdr", "force-ref-scan", "tradeoffs", "replay"}) {
    const ProcessResult help = run_process({paa, command, "--help"});
    EXPECT_EQ(help.exit_code, 0) << command;
    EXPECT_NE(help.output.find("Exit codes"), std::string::npos) << command << help.output;
    EXPECT_EQ(help.output.find("=results/"), std::string::npos) << command << help.output;
  }
}

// --set table.key=value on every command that reads a config, study, problem or recording file
// (issue 13 section 3); paper, diagnosis-proof and diagnosis-fdr read none.
TEST(ExitCodeRule, EveryCommandThatReadsAFileTakesSet) {
  const std::string paa = std::string(PAA_BINARY_DIR) + "/paa";
  if (!std::filesystem::exists(paa)) GTEST_SKIP() << "no built paa at " << paa;
  for (const char* command : {"simulate", "optimize", "sweep", "thresholds", "sensitivity",
                              "diagnose", "force-ref-scan", "tradeoffs", "replay"}) {
    const ProcessResult help = run_process({paa, command, "--help"});
    EXPECT_NE(help.output.find("--set"), std::string::npos) << command << help.output;
  }
}

// `paa --version` names the version, the commit and the build type; an unknown command is
// named as such and refused with the rule's code.
TEST(ExitCodeRule, VersionAndUnknownCommand) {
  const std::string paa = std::string(PAA_BINARY_DIR) + "/paa";
  if (!std::filesystem::exists(paa)) GTEST_SKIP() << "no built paa at " << paa;
  const ProcessResult version = run_process({paa, "--version"});
  EXPECT_EQ(version.exit_code, 0);
  for (const char* words : {"paa 0.", "(commit ", " build)"})
    EXPECT_NE(version.output.find(words), std::string::npos) << version.output;
  const ProcessResult unknown = run_process({paa, "frobnicate"});
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.output.find("unknown command 'frobnicate'"), std::string::npos)
      << unknown.output;
  EXPECT_NE(unknown.output.find("simulate"), std::string::npos) << unknown.output;
}

}  // namespace
}  // namespace paa
