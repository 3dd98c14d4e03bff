// diagnosis_fdr.h: the false-discovery study of `paa diagnose` (issue 11 item 2).
//
// `paa diagnosis-fdr [--out results/diagnosis] [--sets 20] [--seed N] [--threads 2]` makes
// `sets` no-effect and `sets` single-effect recording sets (set k seeded with seed + k), each
// with the nuisances a real stand has and the diagnosis's model does not: the truth integrated
// by CVODE at rtol 1e-12, Coulomb friction smoothed at a speed other than the diagnosis assumes,
// two nominal parameters mis-set at once (alpha and the friction), AR(1)-coloured noise, sensor
// quantisation, sample-time jitter, and a 50 Hz or a 1 kHz stand (alternating). The diagnosis
// runs on each blind; fdr.md / fdr.csv list per set the false names (named but not true), the
// right name found (single-effect sets) and the seed, and the totals.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "studies/diagnosis.h"

namespace paa {

struct FdrSpec {
  int sets = 20;  // per kind (no-effect, single-effect)
  unsigned long seed = 1;
  int threads = 2;
};

struct FdrSetResult {
  std::string name;         // "none_03", "seal_leakage_04"
  std::string true_effect;  // "" for a no-effect set
  std::string nuisances;    // the drawn nuisance values, for the table
  double row_rate = 0.0;    // [Hz]
  unsigned long seed = 0;
  std::vector<std::string> named;
  int false_names = 0;       // named effects other than the true one
  bool right_found = false;  // the true effect named (single-effect sets)
  bool unexplained = false;
  double seconds = 0.0;
};

struct FdrResult {
  FdrSpec spec;
  std::vector<FdrSetResult> sets;
};

// Makes and diagnoses the sets (no files; `progress` gets one line per set).
FdrResult run_diagnosis_fdr(const FdrSpec& spec,
                            const std::function<void(const std::string&)>& progress = {});
// The Markdown report and the CSV table.
std::string fdr_markdown(const FdrResult& result);
std::string fdr_csv(const FdrResult& result);

void register_diagnosis_fdr(CLI::App& app);  // studies/diagnosis_fdr.cpp

}  // namespace paa
