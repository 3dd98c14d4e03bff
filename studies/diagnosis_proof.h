// diagnosis_proof.h: the outputs of `paa diagnose` and the proof study on concealed effects.
//
// `paa diagnosis-proof [--out results/diagnosis] [--seed N] [--effects id,id]` generates
// recording sets with the project's own simulator (core/simulate.h) and writes them with
// core/recording.h write_recording, so that the diagnosis reads them through the real reader:
// for each effect id of RECORDINGS.md the effect is on in the truth while the toml keeps the
// nominal device; stand-like noise (z 20 um, F 3 N, p 2 kPa, T 0.3 K; temperatures at a
// tenth of the 1 kHz row rate); the relay sampled every 1 ms as a microcontroller runs it,
// its valve command recorded; the heat transfer coefficient (or the friction) mildly mis-set;
// four tests per set (triangles at CTRL 300 and 500 N, at 0.5 and 0.3 MPa, and a sine); plus
// two sets with no effect and one with two effects. The diagnosis runs on each without the
// truth, and proof.md / proof.csv compare: true and named effects, fitted and true parameters,
// improvement per channel, time and seed.
#pragma once

#include <CLI/CLI.hpp>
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

void register_diagnosis_proof(CLI::App& app);  // studies/diagnosis_proof.cpp

}  // namespace paa
