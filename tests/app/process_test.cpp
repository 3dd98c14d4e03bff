// process_test.cpp: programs started without a shell (app/process.h).
#include "app/process.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

const std::string kHostile = "a'; touch INJECTED; echo '$(touch X) `touch Y` & | \" \n z";

TEST(RunProcess, ArgumentsReachTheProgramVerbatimAndNothingRuns) {
  const fs::path dir = testing::fresh_dir("verbatim");
  const ProcessResult r = run_process({"printf", "%s|", kHostile, "second"}, dir.string());
  ASSERT_TRUE(r.ok()) << r.error << r.output;
  EXPECT_EQ(r.output, kHostile + "|second|");
  for (const char* f : {"INJECTED", "X", "Y"}) EXPECT_FALSE(fs::exists(dir / f)) << f;
}

TEST(RunProcess, TheWorkingFolderIsSetInTheChildOnly) {
  const fs::path dir = testing::fresh_dir(kHostile);
  const fs::path here = fs::current_path();
  const ProcessResult r = run_process({"pwd"}, dir.string());
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.output, fs::canonical(dir).string() + "\n");
  EXPECT_EQ(fs::current_path(), here);
}

TEST(RunProcess, StatusOfTheProgramIsReported) {
  const ProcessResult fails = run_process({"false"});
  EXPECT_TRUE(fails.started);
  EXPECT_FALSE(fails.ok());
  EXPECT_EQ(fails.exit_code, 1);
  const ProcessResult missing = run_process({"paa-no-such-program"});
  EXPECT_FALSE(missing.started);
  EXPECT_NE(missing.error.find("paa-no-such-program"), std::string::npos) << missing.error;
  const ProcessResult no_dir = run_process({"true"}, "/nonexistent/paa/folder");
  EXPECT_FALSE(no_dir.started);
  EXPECT_NE(no_dir.error.find("/nonexistent/paa/folder"), std::string::npos) << no_dir.error;
}

}  // namespace
}  // namespace paa
