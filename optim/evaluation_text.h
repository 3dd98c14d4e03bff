// evaluation_text.h: one design evaluation's per-speed record as text, full precision, read
// back bit for bit (issue 12): the `speeds` column of the evaluation log (app/evaluation_log.h)
// and the messages that give every MPI rank every rank's results (optim/design_problem.h
// DesignEvaluator::distributed_loop, optim/robust_design.h).
//
// Contract:
// - speed_evaluation_text(s, full): the fields of a SpeedEvaluation, ' ' between them, numbers
//   by format_number (the shortest text that reads back to the same double), '_' an undefined
//   figure. full: every field (kSpeedFieldsFull); else those the optimiser's decisions read
//   (kSpeedFieldsDecision: margins, status, feasibility, which figures are defined, the speed at
//   the end stop). read_speed_evaluation() reads it back strictly (false for a text that does not
//   read); a decision-only record's defined figures it does not hold are NaN. A full record
//   round-trips every field exactly. A non-finite number is a programmer's error (format_number).
// - The strict field readers the log's other cells use: a decimal that takes the whole text, an
//   integer in [lo, hi], a flag 0 or 1; split_fields() cuts at every `sep`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "optim/design_problem.h"

namespace paa {

constexpr int kSpeedFieldsFull = 32;
constexpr int kSpeedFieldsDecision = 13;

std::string speed_evaluation_text(const SpeedEvaluation& s, bool full);
bool read_speed_evaluation(std::string_view text, bool full, SpeedEvaluation* s);

bool read_double_field(std::string_view text, double* value);
bool read_long_field(std::string_view text, long lo, long hi, long* value);
bool read_flag_field(std::string_view text, bool* value);
std::vector<std::string_view> split_fields(std::string_view text, char sep);

}  // namespace paa
