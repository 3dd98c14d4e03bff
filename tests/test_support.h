// test_support.h: what many tests need, written once: a fresh folder per test, and small file
// helpers. (Reference problems with known answers: tests/reference_problems.h.)
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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
// ("8.846200000000001e-05") or a 17-digit number has 16 or 17; table_number() writes 4.
inline int max_significant_digits(const std::string& text) {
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

}  // namespace paa::testing
