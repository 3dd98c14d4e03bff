// exit_code.cpp: the exit-code rule's text (exit_code.h).
#include "studies/exit_code.h"

namespace paa {

const char* const kExitCodeRule =
    "Exit codes (every command): 0 done; 1 bad input (a flag, a file, an output folder) or an "
    "error, named on stderr; 2 a simulation failed (its status is written: simulate, paper); "
    "3 done, but the answer is no (simulate: the impact bottomed out or hit its time limit; "
    "optimize: an infeasible problem or no feasible design).";

}  // namespace paa
