// sweep_parts.h: a sweep's part files (DIR/parts/chunk_NNNNNN.csv) read back as strictly as
// user input: they are the suite's own files, but a crash, a full disk, an editor or another
// program may have left them short, cut, or with rows of some other study.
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

#include "core/text.h"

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
