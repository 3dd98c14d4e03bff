// sweep_part.cpp: the strict check of a sweep's part (sweep_part.h).
#include "studies/sweep_part.h"

#include <fmt/format.h>

#include <stdexcept>

#include "core/text.h"

namespace paa {

namespace {

bool known_status(const std::string& s) {
  if (s == "ok" || s == "bottomed_out") return true;
  // "<word>: <reason>", the word made of lowercase letters and '_' (limit_broken, failure, ...).
  const size_t colon = s.find(": ");
  if (colon == std::string::npos || colon == 0 || colon + 2 >= s.size()) return false;
  for (size_t i = 0; i < colon; ++i) {
    const char c = s[i];
    if (!((c >= 'a' && c <= 'z') || c == '_')) return false;
  }
  return true;
}

}  // namespace

std::string check_part(std::string_view text, const ExpectedPart& expected,
                       std::vector<std::vector<std::string>>* rows) {
  if (text.empty()) return "line 1: empty file";
  if (text.back() != '\n') return "the last line has no newline (the file was cut short)";
  std::vector<std::string> header;
  if (!split_csv_line(expected.header_line, &header)) {
    throw std::logic_error("check_part: the expected header is not a CSV line");
  }
  const size_t n_inputs = expected.inputs.empty() ? 0 : expected.inputs.front().size();
  const size_t status_col = 1 + n_inputs;
  std::vector<std::vector<std::string>> parsed;
  size_t start = 0, line_no = 0;
  std::vector<std::string> cells;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      if (line != expected.header_line) return "line 1: not the header of this sweep";
      continue;
    }
    const size_t row = line_no - 2;
    if (row >= expected.inputs.size()) {
      return fmt::format("line {}: more rows than the chunk's {} points", line_no,
                         expected.inputs.size());
    }
    if (!split_csv_line(line, &cells)) return fmt::format("line {}: a broken quoted cell", line_no);
    if (cells.size() != header.size()) {
      return fmt::format("line {}: {} cells, the header has {}", line_no, cells.size(),
                         header.size());
    }
    if (cells[0] != std::to_string(expected.first_point + static_cast<long>(row))) {
      return fmt::format("line {}: point '{}', expected {}", line_no, cells[0],
                         expected.first_point + static_cast<long>(row));
    }
    for (size_t k = 0; k < n_inputs; ++k) {
      if (cells[1 + k] != expected.inputs[row][k]) {
        return fmt::format("line {}: column '{}' = '{}', this sweep's point has {}", line_no,
                           header[1 + k], cells[1 + k], expected.inputs[row][k]);
      }
    }
    if (!known_status(cells[status_col])) {
      return fmt::format("line {}: status '{}' is not one this sweep writes", line_no,
                         cells[status_col]);
    }
    for (size_t k = status_col + 1; k < cells.size(); ++k) {
      if (!cells[k].empty() && !parse_finite_number(cells[k])) {
        return fmt::format("line {}: column '{}' = '{}' is not a finite number", line_no, header[k],
                           cells[k]);
      }
    }
    parsed.push_back(cells);
  }
  if (line_no < 1) return "line 1: empty file";
  if (parsed.size() != expected.inputs.size()) {
    return fmt::format("{} rows, the chunk has {} points (the file was cut short)", parsed.size(),
                       expected.inputs.size());
  }
  if (rows) *rows = std::move(parsed);
  return "";
}

}  // namespace paa
