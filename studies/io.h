// io.h: what every study writes, written the same way everywhere.
//
// Contract: outputs are whole or absent. write_file_atomic() writes to a temporary file in
// the target's folder, flushes it and renames it over the target, so a reader (or a crash)
// never sees half a file. Numbers go out in the C locale with enough digits to round-trip.
// Plots are PNG files made by gnuplot from a script; a missing gnuplot is reported, not fatal.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace paa {

// Creates the folder (and its parents). Throws std::runtime_error naming it on failure.
void make_directories(const std::string& dir);

// Writes `content` to `path` atomically (temporary file + rename). Throws std::runtime_error
// naming the path on failure.
void write_file_atomic(const std::string& path, const std::string& content);

// Reads a whole file; throws std::runtime_error naming it when it cannot be read.
std::string read_file(const std::string& path);

// A number as text: shortest form that round-trips ("%.17g" trimmed); never "nan" or "inf"
// (a non-finite value is a programming error here and throws std::logic_error).
std::string format_number(double value);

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

// Runs gnuplot on `script` (which must `set output` itself) with `dir` as its working
// directory. Returns false and fills `error` when gnuplot is missing or fails; the script is
// kept beside the plot as NAME.gp so that a reader can rerun it.
bool run_gnuplot(const std::string& dir, const std::string& name, const std::string& script,
                 std::string* error);

// A progress line on the terminal (stderr), rewritten in place when stderr is a terminal and
// printed every few percent otherwise. Thread-safe.
class Progress {
 public:
  Progress(std::string label, long total);
  void advance(long count = 1);
  void finish();

 private:
  std::string label_;
  long total_;
  long done_ = 0;
  int last_percent_ = -1;
  bool tty_;
  double start_;
};

}  // namespace paa
