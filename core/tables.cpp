#include "core/tables.h"

#include "core/check.h"
#include "core/text.h"

namespace paa {

void CsvTable::add_row(std::vector<std::string> cells) {
  PAA_CHECK(cells.size() == header_.size(), "CsvTable: row has " + std::to_string(cells.size()) +
                                                " cells, header " + std::to_string(header_.size()));
  rows_.push_back(std::move(cells));
}

std::string CsvTable::str() const {
  std::string out = csv_line(header_);
  for (const auto& r : rows_) out += csv_line(r);
  return out;
}

void MarkdownTable::add_row(std::vector<std::string> cells) {
  PAA_CHECK(cells.size() == header_.size(), "MarkdownTable: wrong row width");
  rows_.push_back(std::move(cells));
}

std::string MarkdownTable::str() const {
  std::string out = "|";
  for (const auto& h : header_) out += " " + h + " |";
  out += "\n|";
  for (size_t i = 0; i < header_.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : rows_) {
    out += "|";
    for (const auto& c : r) out += " " + c + " |";
    out += "\n";
  }
  return out;
}

}  // namespace paa
