// plots_test.cpp: the gnuplot helpers of app/plots.h make PNG files from CSV columns named
// by their header, keep their scripts, and report a bad plot instead of throwing.
#include "app/plots.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/io.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(testing::TempDir()) / "paa_plots_test" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool is_png(const fs::path& path) {
  if (!fs::exists(path)) return false;
  const std::string s = read_file(path.string());
  return s.size() > 100 && s.substr(0, 8) == "\x89PNG\r\n\x1a\n";
}

TEST(Plots, QuoteEscapesSingleQuotes) {
  EXPECT_EQ(gnuplot_quote("p_C [MPa]"), "'p_C [MPa]'");
  EXPECT_EQ(gnuplot_quote("it's"), "'it''s'");
}

TEST(Plots, OverlayOfTwoFilesByColumnNameAndNumber) {
  const fs::path dir = fresh_dir();
  write_file_atomic((dir / "a.csv").string(), "t,z,F_e\n0,0,1\n1,0.5,2\n2,1,0\n");
  write_file_atomic((dir / "b.csv").string(), "t,z,F_e\n0,0,-1\n1,0.25,-2\n2,1,0\n");
  std::string error;
  ASSERT_TRUE(plot_lines(dir.string(), "overlay", "two curves", "z [mm]", "F_e [N]",
                         {{"a.csv", "z", "F_e", "a's curve", 1e3, 1.0},
                          {"b.csv", "2", "3", "b", 1e3, 1.0, "linespoints"}},
                         &error))
      << error;
  EXPECT_TRUE(is_png(dir / "overlay.png"));
  const std::string script = read_file((dir / "overlay.gp").string());
  EXPECT_NE(script.find("column('F_e')"), std::string::npos);
  EXPECT_NE(script.find("column(3)"), std::string::npos);
  EXPECT_NE(script.find("size 900,600"), std::string::npos);
}

TEST(Plots, TimeseriesMakesFourPlotsAndAMissingFileIsReported) {
  const fs::path dir = fresh_dir();
  write_file_atomic((dir / "ts.csv").string(),
                    "t [s],z [m],zdot [m/s],F_e [N],p_C [Pa],p_D [Pa]\n0,0,0,10,5e5,5e5\n"
                    "0.1,0.01,0.1,50,6e5,4e5\n");
  std::string error;
  std::vector<std::string> written;
  ASSERT_TRUE(plot_timeseries(dir.string(), "ts.csv", "run", "test", &error, &written)) << error;
  ASSERT_EQ(written.size(), 4u);
  for (const char* f :
       {"run_displacement.png", "run_force.png", "run_pressures.png", "run_force_displacement.png"})
    EXPECT_TRUE(is_png(dir / f)) << f;

  EXPECT_FALSE(
      plot_lines(dir.string(), "missing", "t", "x", "y", {{"absent.csv", "t", "z", ""}}, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(plot_lines(dir.string(), "empty", "t", "x", "y", {}, &error));
}

}  // namespace
}  // namespace paa
