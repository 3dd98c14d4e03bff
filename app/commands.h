// commands.h: the subcommands of `paa`. Each command's registration (flags -> spec, run, write,
// exit code) lives in its own file and adds itself to the command line here; app/paa_main.cpp
// calls every register function.
#pragma once

#include <CLI/CLI.hpp>

namespace paa {

void register_simulate(CLI::App& app);         // app/simulate_command.cpp
void register_paper(CLI::App& app);            // app/paper_command.cpp
void register_optimize(CLI::App& app);         // app/optimize_command.cpp
void register_sweep(CLI::App& app);            // app/sweep_command.cpp
void register_thresholds(CLI::App& app);       // app/thresholds_command.cpp
void register_sensitivity(CLI::App& app);      // app/sensitivity_command.cpp
void register_diagnose(CLI::App& app);         // app/diagnose_command.cpp
void register_diagnosis_proof(CLI::App& app);  // app/diagnosis_proof_command.cpp
void register_diagnosis_fdr(CLI::App& app);    // app/diagnosis_fdr_command.cpp
void register_force_ref_scan(CLI::App& app);   // app/force_ref_scan_command.cpp
void register_tradeoffs(CLI::App& app);        // app/tradeoffs_command.cpp
void register_replay(CLI::App& app);           // app/replay_command.cpp

}  // namespace paa
