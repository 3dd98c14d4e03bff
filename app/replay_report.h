// replay_report.h: what is written of `paa replay MODEL.toml RECORDING [--out DIR]
// [--fit-acquisition]` (issue 11 item 5; the command: app/replay_command.cpp): a recording
// replayed on a model, e.g. the calibrated.toml of `paa diagnose`, the way a user checks a
// diagnosis on a recording it has not seen. The job is studies/diagnosis.h replay_recording;
// this file writes its summary.json, replay.md, traces and plot.
#pragma once

#include <string>

#include "studies/diagnosis.h"

namespace paa {

// DIR/summary.json ("paa-replay/1": provenance with the model's and the recording's files and
// their FNV-1a hashes, model, recording, RMSE per channel, what was fitted on the recording),
// DIR/replay.md (4 significant figures), DIR/traces/CH.csv (t [s], measured, model, residual in
// the channel's SI unit), DIR/traces/replay_drive.csv and replay_valve.csv, and DIR/replay.png
// (app/diagnosis_plots.h: per channel the model as a line, the measured samples as points
// drawn above it; then z [mm] and the valve, one time axis). Returns the plot error ("" when
// the plot was made; a missing gnuplot is not fatal).
std::string write_replay(const ReplayResult& result, const std::string& model_path,
                         const std::string& dir);

}  // namespace paa
