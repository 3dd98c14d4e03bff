// diagnosis_fdr_report.h: what is written of the false-discovery study
// (studies/diagnosis_fdr.h): fdr.md (the totals, how the sets were made, one row per set) and
// fdr.csv (one row per set, the unit in the column name). Every number comes from the FdrResult.
#pragma once

#include <string>

#include "studies/diagnosis_fdr.h"

namespace paa {

std::string fdr_markdown(const FdrResult& result);
std::string fdr_csv(const FdrResult& result);

}  // namespace paa
