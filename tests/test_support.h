// test_support.h: what many tests need, written once: a fresh folder per test, and small file
// helpers. (Reference problems with known answers: tests/reference_problems.h.)
#pragma once

#include <gtest/gtest.h>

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

// A file of the repository (PAA_SOURCE_DIR, set by tests/CMakeLists.txt).
inline fs::path source_path(const std::string& relative) {
  return fs::path(PAA_SOURCE_DIR) / relative;
}

}  // namespace paa::testing
