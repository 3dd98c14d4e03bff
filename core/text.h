// text.h: the text codecs every reader and writer of the suite shares, written once.
//
// - Numbers: format_number() is the shortest "%.17g"-trimmed text that reads back to the same
//   double (C locale), for machines; table_number() is 4 significant figures, for people;
//   parse_decimal() reads a C-locale decimal that takes the whole text (no spaces, no nan/inf, no
//   hex, at most one leading '+', never "+-").
// - CSV lines (RFC 4180): csv_line() quotes a cell where it must; split_csv_line() is its
//   strict inverse for one line without an embedded newline.
// - Fnv64: the FNV-1a 64-bit hash (resume keys: a study, its drive table and the program).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace paa {

// A number as text: the shortest form that round-trips. A non-finite value is a programmer's
// error here (every writer checks a figure before it formats it): ProgrammerError.
std::string format_number(double value);

// A number for people (Markdown tables, report sentences): `significant` significant figures
// (default 4), trailing zeros of a fraction dropped; plain decimals for 1e-3 <= |v| < 1e6
// ("0.9994", "259800", "20"), scientific notation outside ("8.846e-05"). Not for machines: CSV
// and JSON keep format_number(). A non-finite value is a programmer's error, as above.
std::string table_number(double value, int significant = 4);
// printf's "%.*f" and "%.*e" (C locale): `digits` decimals, fixed or scientific; any value (a
// non-finite one prints as printf prints it). For people's tables where the column fixes the
// decimals (the paper's figures.md, the simulate summary).
std::string fixed_decimals(double value, int digits);
std::string scientific_number(double value, int digits);

enum class DecimalStatus { kOk, kNotANumber, kNotFinite, kOutOfRange };
DecimalStatus parse_decimal(std::string_view text, double* value);
// The value of a whole-text finite decimal, or nothing.
std::optional<double> parse_finite_number(std::string_view text);

// One CSV line of `cells` with its newline; a cell holding ',', '"', CR or LF is quoted.
std::string csv_line(const std::vector<std::string>& cells);
// Splits one CSV line; false for a quote that is not closed or text right after a closing quote.
bool split_csv_line(std::string_view line, std::vector<std::string>* cells);
// The lines of a text (a final newline ends the last line; a CR before a LF is dropped).
std::vector<std::string> text_lines(const std::string& text);

// FNV-1a 64 over bytes, accumulated.
class Fnv64 {
 public:
  void add(const void* data, size_t n);
  void add(std::string_view text) { add(text.data(), text.size()); }
  void add(double v) { add(&v, sizeof v); }
  std::string hex() const;  // 16 hex digits

 private:
  uint64_t h_ = 1469598103934665603ull;
};

// Fnv64 of a text, as 16 hex digits.
std::string text_hash(std::string_view text);

// "START:STOP:COUNT" -> COUNT values evenly spaced from START to STOP ("1:5:9" -> 1, 1.5, ...,
// 5; COUNT an integer in [1, 10000]; COUNT 1 needs START = STOP and START = STOP needs COUNT
// 1). Throws InputError "<flag> <text>: <rule>" (e.g. "--speeds 5:1:3: STOP must be >= START").
std::vector<double> parse_start_stop_count(const std::string& text, const std::string& flag);

// A file name made from a name that came from data (a recording's stem): every character but
// letters, digits and "._+-" becomes '_', a leading '.' or '-' too, so that output files named
// after it are plain names. Empty input gives "_".
std::string safe_file_stem(const std::string& name);

// A name that came from data (a file or folder name, a recording's stem) made safe to stand in
// one line of a comment: every control character (bytes below 0x20 and 0x7f) is written as a
// C-style escape (a newline becomes backslash-n, a tab backslash-t, ESC backslash-x1b), so that
// a newline in a name cannot end a TOML comment and start a key. Other bytes (UTF-8 included)
// are kept.
std::string one_line(std::string_view name);

}  // namespace paa
