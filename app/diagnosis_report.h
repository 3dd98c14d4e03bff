// diagnosis_report.h: what is written of a diagnosis (studies/diagnosis.h DiagnosisReport):
// its JSON, Markdown and calibrated.toml, and the files of `paa diagnose` and of each set of the
// proof (app/diagnosis_proof_report.h).
// Nothing here computes a figure of the diagnosis: every number comes from the report.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "studies/diagnosis.h"

namespace paa {

// RECORDINGS.md "paa-diagnosis/1" JSON, and the Markdown report (verdict first).
std::string report_json(const DiagnosisReport& report);
// The provenance of report.json and of report.md's paragraph: the recording set's
// (provenance_json of app/report_json.h) with the --set overrides its tomls were read with.
nlohmann::json diagnosis_provenance(const DiagnosisReport& report);
std::string report_markdown(const DiagnosisReport& report);

// calibrated.toml (issue 11 item 5): the report's calibrated_model as config tables
// (core/config.h to_toml, without [test]: the drive is the user's), headed by comments that name
// the recordings it was fitted on, the verdict, which recordings' acquisition an acquisition
// effect's table holds (or, with several acquisitions, their per-recording values, left out of
// the tables), and the fitted initial temperatures. parse_config reads it back to the same
// values.
std::string calibrated_toml(const DiagnosisReport& report);

// Writes report.json, report.md, calibrated.toml (calibrated_toml above), per
// recording channel DIR/traces/REC_CH.csv (headers with their SI unit), DIR/traces/REC_drive.csv
// and REC_valve.csv, and one plot per recording (DIR/REC.png, app/diagnosis_plots.h: each
// channel's baseline and final model lines under the measured points, the residuals with the
// mismatch windows shaded, and a last row with z [mm] and the valve, one time axis). Returns
// the plot errors, one per line (empty when every plot was made; a missing gnuplot is not
// fatal). `max_plots` limits the recordings plotted (and their traces written), in set order;
// < 0 = all.
std::string write_diagnosis(const DiagnosisReport& report, const std::string& dir,
                            int max_plots = -1);

}  // namespace paa
