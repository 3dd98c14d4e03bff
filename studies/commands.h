// commands.h: forwarding header. The subcommands' list is app/commands.h; this file stays while
// the diagnosis commands (studies/diagnose_command.cpp, diagnosis_proof.cpp, diagnosis_fdr.cpp)
// still live in studies/ and include it (they move to app/ with the rest of the diagnosis).
#pragma once

#include "app/commands.h"
