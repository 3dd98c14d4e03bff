// sweep_part.h: what one chunk's part of a sweep must hold (a whole CSV of the chunk's rows) and
// its check, read as strictly as user input: a part is the suite's own file, but a crash, a full
// disk, an editor or another program may have left it short, cut, or with rows of some other
// study. The parts folder that keeps the parts on disk (the command line's SweepChunkStore):
// app/sweep_parts.h.
//
// Contract: check_part() accepts a part only when it is exactly what this sweep would have
// written for that chunk: the header line of the study; one row per point of the chunk, in
// order, each with as many cells as the header; the point number and every parameter cell
// equal to the chunk's own points (format_number text); a status of the known forms ("ok",
// "bottomed_out", "limit_broken: ...", "failure: ...", "invalid: ...", or any other single
// word followed by ": " and a reason); every figure cell empty or a finite C-locale number;
// the file ending with a newline. Anything else is reported as "line N: <what>" and the chunk
// is computed again; nothing of a rejected part is used.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace paa {

// What one chunk's part must hold.
struct ExpectedPart {
  std::string header_line;                       // the CSV header, without the newline
  long first_point = 0;                          // index of the chunk's first point
  std::vector<std::vector<std::string>> inputs;  // per row: the parameter cells (format_number)
};

// "" when `text` is a valid part for `expected` (its rows, split, in `rows` when given), else
// what is wrong, e.g. "line 5: 12 cells, the header has 17".
std::string check_part(std::string_view text, const ExpectedPart& expected,
                       std::vector<std::vector<std::string>>* rows = nullptr);

}  // namespace paa
