// names_test.cpp: every name table of optim/ used both ways (core/names.h).
#include <gtest/gtest.h>

#include "optim/design_problem.h"
#include "optim/forward_sensitivity.h"
#include "optim/least_squares.h"
#include "optim/nlopt_driver.h"
#include "tests/test_support.h"

namespace paa {
namespace {

TEST(NameTables, EveryOptimTableIsUsedBothWays) {
  testing::expect_table_both_ways(kThresholdModeNames, "kThresholdModeNames");
  testing::expect_table_both_ways(kGlobalAlgorithmNames, "kGlobalAlgorithmNames");
  testing::expect_table_both_ways(kDesignVariableNames, "kDesignVariableNames");
  testing::expect_table_both_ways(kObjectiveNames, "kObjectiveNames");
  testing::expect_table_both_ways(kLeastSquaresStatusNames, "kLeastSquaresStatusNames");
  testing::expect_table_both_ways(kSensitivityParameterKeys, "kSensitivityParameterKeys");
}

}  // namespace
}  // namespace paa
