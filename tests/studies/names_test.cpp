// names_test.cpp: every name table of studies/ used both ways (core/names.h).
#include <gtest/gtest.h>

#include "studies/tradeoffs.h"
#include "tests/test_support.h"

namespace paa {
namespace {

TEST(NameTables, EveryStudiesTableIsUsedBothWays) {
  testing::expect_table_both_ways(kTradeoffAxisNames, "kTradeoffAxisNames");
}

}  // namespace
}  // namespace paa
