// tables.h: the tables every report is made of, as text (no file is written here: app/io.h
// write_file_atomic writes them).
#pragma once

#include <string>
#include <vector>

namespace paa {

// CSV: a header and rows of cells, RFC-4180 quoting where a cell needs it.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> cells);
  std::string str() const;
  size_t rows() const { return rows_.size(); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// Markdown table with a header row; cells are used as given.
class MarkdownTable {
 public:
  explicit MarkdownTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> cells);
  std::string str() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace paa
