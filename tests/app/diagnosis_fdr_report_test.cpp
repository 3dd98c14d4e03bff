// Tests of app/diagnosis_fdr_report.h: fdr.md and fdr.csv of the false-discovery study in its
// smallest size (one set of each kind; its values: tests/studies/diagnosis_fdr_test.cpp).
#include "app/diagnosis_fdr_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "studies/diagnosis_fdr.h"

namespace paa {
namespace {

TEST(DiagnosisFdrReport, CountsTheFalseNamesAndWritesOneRowPerSet) {
  FdrSpec spec;
  spec.sets = 1;
  spec.seed = 1;
  const FdrResult r = run_diagnosis_fdr(spec);
  ASSERT_EQ(r.sets.size(), 2u);
  const std::string md = fdr_markdown(r), csv = fdr_csv(r);
  EXPECT_NE(md.find("No-effect sets: **0 false names in 1 sets**"), std::string::npos) << md;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;  // header + 2 rows
}

}  // namespace
}  // namespace paa
