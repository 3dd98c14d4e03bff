// diagnosis_report.h: what is written of a diagnosis (studies/diagnosis.h DiagnosisReport):
// the files of `paa diagnose` and of each set of the proof (app/diagnosis_proof_report.h).
// Nothing here computes a figure of the diagnosis: every number comes from the report.
#pragma once

#include <string>

#include "studies/diagnosis.h"

namespace paa {

// Writes report.json, report.md, calibrated.toml (studies/diagnosis.h calibrated_toml), per
// recording channel DIR/traces/REC_CH.csv (headers with their SI unit), DIR/traces/REC_drive.csv
// and REC_valve.csv, and one plot per recording (DIR/REC.png, studies/diagnosis_plots.h: each
// channel's baseline and final model lines under the measured points, the residuals with the
// mismatch windows shaded, and a last row with z [mm] and the valve, one time axis). Returns
// the plot errors, one per line (empty when every plot was made; a missing gnuplot is not
// fatal). `max_plots` limits the recordings plotted (and their traces written), in set order;
// < 0 = all.
std::string write_diagnosis(const DiagnosisReport& report, const std::string& dir,
                            int max_plots = -1);

}  // namespace paa
