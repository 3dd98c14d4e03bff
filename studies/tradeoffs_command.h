// tradeoffs_command.h: the report of `paa tradeoffs` (studies/tradeoffs.h says what it holds).
#pragma once

#include <string>

#include "studies/output_folder.h"
#include "studies/tradeoffs.h"

namespace paa {

// Stages in `folder` (committed by the caller): tradeoffs.csv, tradeoffs.json, tradeoffs.md,
// tradeoffs_deceleration.csv / tradeoffs_stroke.csv (the plots' data), the PNG plots (when
// `plots`) and designs/*.toml. `command` is the command line the report names.
void write_tradeoffs(OutputFolder& folder, const TradeoffResult& result, bool plots,
                     const std::string& command);

}  // namespace paa
