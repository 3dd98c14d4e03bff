// commands.h: the subcommands of `paa`. Each lives in its own file under studies/ and adds
// itself to the command line here; paa_main.cpp calls every register function.
#pragma once

#include <CLI/CLI.hpp>

namespace paa {

void register_simulate(CLI::App& app);         // studies/simulate_command.cpp
void register_paper(CLI::App& app);            // studies/paper.cpp
void register_optimize(CLI::App& app);         // studies/optimize_command.cpp
void register_sweep(CLI::App& app);            // studies/sweep.cpp
void register_thresholds(CLI::App& app);       // studies/thresholds.cpp
void register_sensitivity(CLI::App& app);      // studies/sensitivity.cpp
void register_diagnose(CLI::App& app);         // studies/diagnose_command.cpp
void register_diagnosis_proof(CLI::App& app);  // studies/diagnosis_proof.cpp
void register_diagnosis_fdr(CLI::App& app);    // studies/diagnosis_fdr.cpp
void register_force_ref_scan(CLI::App& app);   // studies/force_ref_scan.cpp
void register_replay(CLI::App& app);           // studies/replay.cpp

}  // namespace paa
