// cli_checks.h: the rules of the command-line flags every command shares, as CLI11 validators,
// so that a nonsense value is refused before any file is read or written, with a message that
// names the flag (CLI11 prefixes it: "--rtol: nan: must be a finite number in [1e-14, 1e-2]").
//
// The validators see the flag's text before it is converted, so "-1" for an unsigned seed or
// "nan" for a tolerance never reaches the command.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "studies/exit_code.h"

namespace paa {

// Relative tolerance: a finite number in [1e-14, 1e-2]. Below 1e-14 no double-precision
// integrator can keep the error (CVODE refuses it, a fixed-order method takes ever smaller
// steps); above 1e-2 the figures mean nothing.
CLI::Validator rtol_check();

// Worker threads: an integer in [1, 1024]. (Leave the flag out for every core.)
CLI::Validator threads_check();

// `--set table.key=value` (repeatable; core/overrides.h): what-if runs without editing the
// command's config, problem or study file (`what` names it in the help). The texts are parsed
// by parse_overrides when the file is read.
void add_set_option(CLI::App* command, std::vector<std::string>* sets, const std::string& what);

// A seed: an integer in [0, 2^64 - 1] written without a sign.
CLI::Validator seed_check();

// An integer count in [min, max] (e.g. --points, --max-steps).
CLI::Validator count_check(long long min, long long max);

// A finite number >= 0 (e.g. --significance).
CLI::Validator non_negative_check();

// The exit code `paa` returns (ExitCode, studies/exit_code.h): the callbacks of the subcommands set
// it (0 unless set).
int& command_exit_code();

}  // namespace paa
