// io.h: what every study writes, written the same way everywhere.
//
// Contract: outputs are whole or absent. write_file_atomic() writes to a temporary file in
// the target's folder, flushes it and renames it over the target, so a reader (or a crash)
// never sees half a file. Numbers go out in the C locale with enough digits to round-trip.
// Plots: studies/plots.h (run_gnuplot).
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/text.h"

namespace paa {

// Creates the folder (and its parents). Throws std::runtime_error naming it on failure.
void make_directories(const std::string& dir);

// Writes `content` to `path` atomically (a temporary file in the same folder, then rename).
// Throws std::runtime_error naming the path and the system's reason on failure (e.g. "x.csv:
// cannot write: No space left on device"); the temporary file is removed then.
void write_file_atomic(const std::string& path, const std::string& content);

// Reads a whole file; throws std::runtime_error naming it when it cannot be read.
std::string read_file(const std::string& path);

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

// A file name made from a name that came from data (a recording's stem): every character but
// letters, digits and "._+-" becomes '_', a leading '.' or '-' too, so that output files named
// after it are plain names. Empty input gives "_".
std::string safe_file_stem(const std::string& name);

// A progress line on the terminal (stderr), rewritten in place when stderr is a terminal and
// printed every 10 % otherwise: done/total, percent, elapsed time and, once 1 % or 2 s of the
// work is done, an estimate of the time left (elapsed / done * remaining: assumes the remaining
// items cost what the done ones did on average). Thread-safe.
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

// The FNV-1a hash of the running program's bytes (/proc/self/exe, read once; "unknown" where
// it cannot be read): a resume key with it refuses the state of any other build.
const std::string& program_hash();

}  // namespace paa
