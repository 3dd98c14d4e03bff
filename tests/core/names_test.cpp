// names_test.cpp: every name table of core/ used both ways (core/names.h); the tables of optim/
// and studies/: tests/optim/names_test.cpp, tests/studies/names_test.cpp.
#include <gtest/gtest.h>

#include "core/device.h"
#include "core/drives.h"
#include "core/effects.h"
#include "core/figures.h"
#include "core/integrator.h"
#include "core/model.h"
#include "core/quantity.h"
#include "tests/test_support.h"

namespace paa {
namespace {

TEST(NameTables, EveryCoreTableIsUsedBothWays) {
  testing::expect_table_both_ways(kDriveNames, "kDriveNames");
  testing::expect_table_both_ways(kIntegratorNames, "kIntegratorNames");
  testing::expect_table_both_ways(kGasModelNames, "kGasModelNames");
  testing::expect_table_both_ways(kEffectDomainNames, "kEffectDomainNames");
  testing::expect_table_both_ways(kQuantityNames, "kQuantityNames");
  testing::expect_table_both_ways(kModelParameterKeys, "kModelParameterKeys");
  testing::expect_table_both_ways(kStatusNames, "kStatusNames");
  testing::expect_table_both_ways(kImpactEndNames, "kImpactEndNames");
  testing::expect_table_both_ways(kOutcomeNames, "kOutcomeNames");
}

}  // namespace
}  // namespace paa
