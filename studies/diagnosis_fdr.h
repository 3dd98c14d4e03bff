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

#include <string>
#include <vector>

#include "studies/diagnosis.h"
#include "studies/job_context.h"

namespace paa {

struct FdrSpec {
  int sets = 20;  // per kind (no-effect, single-effect)
  unsigned long seed = 1;
  int threads = 2;  // parallel simulations of each diagnosis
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

// Makes and diagnoses set k of the study (0 <= k < 2 spec.sets: the no-effect sets first, then
// the single-effect ones), as run_diagnosis_fdr does.
FdrSetResult run_fdr_set(const FdrSpec& spec, int k);

// Makes and diagnoses the sets (no file, no stderr: one log line per set through the context;
// the diagnoses' threads are spec.threads).
// What is written of it: app/diagnosis_fdr_report.h; the command: app/diagnosis_fdr_command.cpp.
FdrResult run_diagnosis_fdr(const FdrSpec& spec, const JobContext& context = {});

}  // namespace paa
