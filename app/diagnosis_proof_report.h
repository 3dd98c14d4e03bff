// diagnosis_proof_report.h: what is written of the proof study (studies/diagnosis_proof.h):
// proof.csv (one row per set, SI units, the unit in the column name), proof.md (the table, how
// the recordings were made, the effect sizes and the honest limits) and each set's folder
// sets/SET (app/diagnosis_report.h write_diagnosis, the first recording plotted) beside the
// recordings the command's store wrote there (sets/SET/recordings). Nothing here computes a
// figure of the proof: every number comes from the ProofResult.
#pragma once

#include <string>

#include "studies/diagnosis_proof.h"

namespace paa {

std::string proof_csv(const ProofResult& result);
// `out`: the output folder as the user named it (proof.md's regenerate line).
std::string proof_markdown(const ProofResult& result, const std::string& out);
// Writes the files into DIR (an existing folder, the command's staging copy); returns the plot
// errors, one per line ("" when every plot was made; a missing gnuplot is not fatal).
std::string write_proof(const ProofResult& result, const std::string& dir, const std::string& out);

}  // namespace paa
