// replay.h: `paa replay MODEL.toml RECORDING [--out DIR] [--fit-acquisition]` (issue 11 item 5):
// a recording replayed on a model, e.g. the calibrated.toml of `paa diagnose`, the way a user
// checks a diagnosis on a recording it has not seen. The method is studies/diagnosis.h
// replay_recording; this file writes its summary.json, replay.md, traces and plot.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "studies/diagnosis.h"

namespace paa {

// DIR/summary.json ("paa-replay/1": model, recording, RMSE per channel, what was fitted on the
// recording), DIR/replay.md, DIR/traces/CH.csv (t, measured, model, residual) and DIR/replay.png
// (per channel: the model as a line, the measured samples as points drawn above it). Returns
// the plot error ("" when the plot was made; a missing gnuplot is not fatal).
std::string write_replay(const ReplayResult& result, const std::string& model_path,
                         const std::string& dir);

void register_replay(CLI::App& app);

}  // namespace paa
