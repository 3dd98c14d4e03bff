// robustness_test.cpp: the bad-input suite (issue 8). One test per class of the catalogue
// (tests/robustness/catalogue.h): every case of the class is run on the built `paa` and must
// get what the catalogue says (exit code, the message naming file, key or line, nothing
// written or lost). results/robustness.md is the same catalogue's table (robustness_report).
#include <gtest/gtest.h>

#include <string>

#include "tests/robustness/catalogue.h"

namespace paa::robustness {
namespace {

class BadInput : public testing::TestWithParam<std::string> {};

TEST_P(BadInput, EveryCaseGetsWhatTheCatalogueSays) {
  const fs::path work = fs::path(testing::TempDir()) / "paa_robustness" / GetParam();
  fs::remove_all(work);
  fs::create_directories(work);
  int cases = 0;
  for (const Case& c : catalogue()) {
    if (c.cls != GetParam()) continue;
    ++cases;
    const CaseResult r = run_case(c, paa_binary(), work);
    EXPECT_TRUE(r.passed) << c.name << ": " << r.failure << "\n  (" << outcome_name(r.outcome)
                          << "; first line of stderr: " << r.message << ")";
  }
  EXPECT_GT(cases, 0);
  fs::remove_all(work);
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string name;
  for (char ch : info.param) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Classes, BadInput, testing::ValuesIn(case_classes()), test_name);

}  // namespace
}  // namespace paa::robustness
