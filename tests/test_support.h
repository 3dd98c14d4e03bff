// test_support.h: what many tests need, written once: a fresh folder per test, and small file
// helpers. (Reference problems with known answers: tests/reference_problems.h.)
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/names.h"
#include "core/text.h"

namespace paa::testing {

namespace fs = std::filesystem;

// An empty folder under the test temp dir named after the running test ("Suite.Name"), or
// after `name` below it when given; removed and made again on every call.
inline fs::path fresh_dir(const std::string& name = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(::testing::TempDir()) / "paa_tests" /
                 (std::string(info->test_suite_name()) + "." + info->name());
  if (!name.empty()) dir /= name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Writes a whole file (its folder made); fails the test when it cannot.
inline void write_file(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

// The whole file ("" when it cannot be read).
inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The most significant digits of any number written in `text` (a run of digits with at most
// one '.', leading zeros not counted, an integer's trailing zeros not counted, an exponent not
// counted; digits inside a name such as "tri_300N" count as a number too). A float artefact
// ("8.846200000000001e-05") or a 17-digit number has 16 or 17; table_number() writes 4. The
// provenance paragraph ("Made by paa ...", studies/summary.h provenance_text) is left out: its
// commit and FNV-1a hashes are hexadecimal names, not numbers.
inline int max_significant_digits(const std::string& all) {
  std::string text;
  for (size_t a = 0; a < all.size();) {
    size_t b = all.find('\n', a);
    b = b == std::string::npos ? all.size() : b + 1;
    if (all.compare(a, 8, "Made by ") != 0) text.append(all, a, b - a);
    a = b;
  }
  int most = 0;
  size_t i = 0;
  while (i < text.size()) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    // An exponent's digits ("e-05", "e+12") are not a number of their own.
    const bool exponent = i >= 1 && (text[i - 1] == 'e' || text[i - 1] == 'E' ||
                                     ((text[i - 1] == '-' || text[i - 1] == '+') && i >= 2 &&
                                      (text[i - 2] == 'e' || text[i - 2] == 'E')));
    std::string digits;
    bool point = false;
    for (; i < text.size(); ++i) {
      const char c = text[i];
      if (std::isdigit(static_cast<unsigned char>(c))) {
        digits += c;
      } else if (c == '.' && !point && i + 1 < text.size() &&
                 std::isdigit(static_cast<unsigned char>(text[i + 1]))) {
        point = true;
      } else {
        break;
      }
    }
    if (exponent) continue;
    const size_t first = digits.find_first_not_of('0');
    if (first == std::string::npos) continue;
    digits = digits.substr(first);
    if (!point) digits = digits.substr(0, digits.find_last_not_of('0') + 1);
    most = std::max(most, static_cast<int>(digits.size()));
  }
  return most;
}

// A file of the repository (PAA_SOURCE_DIR, set by tests/CMakeLists.txt).
inline fs::path source_path(const std::string& relative) {
  return fs::path(PAA_SOURCE_DIR) / relative;
}

// Issue 13 sections 2-3: numbers for people and CSV headers with units, checked.
// The significant figures of a number as written for people: digits without sign, exponent,
// leading zeros and (for an integer) trailing zeros ("0.0012" 2, "259800" 4, "8.846e-05" 4,
// "0.9994" 4); nothing for a text that is not a number.
inline std::optional<int> significant_figures(const std::string& cell) {
  if (!parse_finite_number(cell)) return std::nullopt;
  std::string mantissa = cell.substr(0, cell.find_first_of("eE"));
  if (!mantissa.empty() && (mantissa[0] == '-' || mantissa[0] == '+')) mantissa.erase(0, 1);
  const bool integer = mantissa.find('.') == std::string::npos;
  std::string digits;
  for (char c : mantissa)
    if (c != '.') digits += c;
  digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
  if (integer) digits.erase(std::min(digits.find_last_not_of('0') + 1, digits.size()));
  return static_cast<int>(digits.size());
}

// Every number in the Markdown tables of `md` with more than 4 significant figures, as
// "header: cell", except the deliberate ones: the objective columns (fixed 4 decimals, which a
// max_speed objective or a penalised -1 - violation can make longer) and counts (evaluations,
// simulations, switches, seeds, iterations, samples: exact integers, not measurements).
inline std::vector<std::string> long_table_numbers(const std::string& md) {
  std::vector<std::string> found, header;
  bool in_table = false;
  for (const std::string& line : text_lines(md)) {
    if (line.empty() || line[0] != '|') {
      in_table = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) {
      const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    if (!in_table) {
      header = cells;
      in_table = true;
      continue;
    }
    if (!cells.empty() && cells[0].rfind("---", 0) == 0) continue;  // the separator row
    for (size_t i = 0; i < cells.size() && i < header.size(); ++i) {
      const std::optional<int> n = significant_figures(cells[i]);
      if (!n || *n <= 4) continue;
      const std::string& h = header[i];
      const bool integer = cells[i].find_first_of(".eE") == std::string::npos;
      bool deliberate = h.find("objective") != std::string::npos ||
                        h.find("best after global") != std::string::npos;
      for (const char* count : {"evaluations", "simulations", "switch", "seed", "iterations",
                                "samples", "of", "speeds broken"})
        deliberate = deliberate || (integer && h.find(count) != std::string::npos);
      if (!deliberate) found.push_back(h + ": " + cells[i]);
    }
  }
  return found;
}

// The header cells of a CSV text whose column holds numbers but whose name carries no unit
// ("name [unit]", [-] for a dimensionless one); text columns (stage, run) need none.
inline std::vector<std::string> numeric_columns_without_unit(const std::string& csv) {
  const std::vector<std::string> lines = text_lines(csv);
  std::vector<std::string> header, cells, missing;
  if (lines.size() < 2 || !split_csv_line(lines[0], &header)) return {"(no header and row)"};
  std::vector<bool> numeric(header.size(), false);
  for (size_t l = 1; l < lines.size(); ++l) {
    if (!split_csv_line(lines[l], &cells)) return {"(bad line " + lines[l] + ")"};
    for (size_t i = 0; i < cells.size() && i < header.size(); ++i)
      numeric[i] = numeric[i] || parse_finite_number(cells[i]).has_value();
  }
  for (size_t i = 0; i < header.size(); ++i) {
    const size_t open = header[i].rfind(" [");
    const bool unit = open != std::string::npos && header[i].back() == ']';
    if (numeric[i] && !unit) missing.push_back(header[i]);
  }
  return missing;
}

// Issue 13 section 3: every column of every CSV the suite writes carries its unit ("name
// [unit]", [-] dimensionless) unless it is, by this explicit list, an index (a row's number or
// seed: integers, no unit) or a name (text cells: ids, outcomes, notes; yes/no flags).
inline const std::set<std::string> kIndexColumns = {"point", "seed"};
inline const std::set<std::string> kNameColumns = {
    "set",           "series",  "path",       "outcome",        "status",
    "stage",         "mode",    "axis",       "design_file",    "infeasible_reason",
    "test",          "figure",  "parameter",  "parameter_unit", "figure_unit",
    "method",        "smooth",  "note",       "true_effects",   "true_effect",
    "named_effects", "correct", "parameters", "unexplained",    "nuisances",
    "run",           "speeds"};  // evaluations.csv: each speed's record, serialised

// The header cells of a CSV text without a unit that are neither an index nor a name column
// of the lists above, and the name columns that hold a number (they would need a unit).
inline std::vector<std::string> columns_without_unit(const std::string& csv) {
  std::vector<std::string> missing;
  const std::vector<std::string> numeric = numeric_columns_without_unit(csv);
  std::vector<std::string> header;
  const std::vector<std::string> lines = text_lines(csv);
  if (lines.empty() || !split_csv_line(lines[0], &header)) return {"(no header)"};
  for (const std::string& h : header) {
    const size_t open = h.rfind(" [");
    if (open != std::string::npos && h.back() == ']') continue;
    const bool numbers = std::find(numeric.begin(), numeric.end(), h) != numeric.end();
    if (kIndexColumns.count(h) || (kNameColumns.count(h) && !numbers)) continue;
    missing.push_back(h);
  }
  return missing;
}

// columns_without_unit over every *.csv under `dir` (recursively), as "file: column", file
// relative to `dir`; the recordings (a recordings/ folder, NAME.csv of RECORDINGS.md: an input
// format whose header is fixed, t, z, F, p_C, ... with the units in that document) left out.
inline std::vector<std::string> csv_columns_without_unit(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().extension() != ".csv") continue;
    const fs::path rel = fs::relative(e.path(), dir);
    if (rel.parent_path().filename() == "recordings") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    for (const std::string& c : columns_without_unit(text.str()))
      found.push_back(rel.generic_string() + ": " + c);
  }
  std::sort(found.begin(), found.end());
  return found;
}

// A name table used both ways (core/names.h): its names and its values each appear once, every
// value's name finds that value, and an unknown name is an InputError that lists every name.
template <class E, size_t N>
void expect_table_both_ways(const NameTable<E, N>& table, const char* what) {
  std::set<std::string> names;
  for (const NameEntry<E>& e : table.entries()) {
    EXPECT_TRUE(names.insert(e.name).second) << what << ": the name " << e.name << " twice";
    int same_value = 0;
    for (const NameEntry<E>& f : table.entries()) same_value += f.value == e.value ? 1 : 0;
    EXPECT_EQ(same_value, 1) << what << ": " << e.name << "'s value has more than one name";
    EXPECT_EQ(std::string(table.name(e.value)), e.name) << what;
    ASSERT_TRUE(table.find(e.name).has_value()) << what << ": " << e.name;
    EXPECT_TRUE(*table.find(e.name) == e.value) << what << ": " << e.name;
  }
  EXPECT_EQ(names.size(), N) << what;
  try {
    table.parse("no such name", "t.toml: [x] key");
    ADD_FAILURE() << what << ": an unknown name was taken";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("t.toml: [x] key = \"no such name\""), std::string::npos) << message;
    for (const std::string& n : names)
      EXPECT_NE(message.find("\"" + n + "\""), std::string::npos) << what << ": " << message;
  }
}

}  // namespace paa::testing
