// sweep_part_test.cpp: a sweep's part files read back strictly (studies/sweep_part.h).
#include "studies/sweep_part.h"

#include <gtest/gtest.h>

#include <string>

#include "core/text.h"

namespace paa {
namespace {

const char* kHeader = "point,test.speed,status,peak_force,steps";

ExpectedPart expected() {
  ExpectedPart e;
  e.header_line = kHeader;
  e.first_point = 4;
  e.inputs = {{"3"}, {"5"}};
  return e;
}

const std::string kGood =
    std::string(kHeader) + "\n4,3,ok,812.5,40\n5,5,\"failure: step_failure: h, below h_min\",,\n";

TEST(SweepParts, AWholePartOfThisChunkIsAccepted) {
  std::vector<std::vector<std::string>> rows;
  EXPECT_EQ(check_part(kGood, expected(), &rows), "");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][2], "failure: step_failure: h, below h_min");
  EXPECT_EQ(check_part(std::string(kHeader) + "\r\n4,3,ok,812.5,40\r\n5,5,ok,1,2\r\n", expected()),
            "");
}

TEST(SweepParts, EveryCorruptionIsNamedByLine) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kGood;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::pair<std::string, std::string> cases[] = {
      {"", "empty file"},
      {kGood.substr(0, kGood.size() - 10), "cut short"},                 // no final newline
      {with("4,3,ok,812.5,40\n", "4,3,ok\n"), "line 2: 3 cells"},        // a short row
      {with("812.5", "8x2"), "line 2: column 'peak_force' = '8x2'"},     // stod would take 8
      {with("812.5", "nan"), "not a finite number"},                     // a NaN is refused
      {with("812.5", "1e999"), "not a finite number"},                   // out of range
      {with("4,3,", "7,3,"), "line 2: point '7', expected 4"},           // another chunk's row
      {with("4,3,", "4,4,"), "column 'test.speed' = '4'"},               // another study's point
      {with(",ok,", ",great,"), "status 'great'"},                       // not a status
      {with("point,", "pt,"), "line 1: not the header"},                 // another sweep
      {kGood.substr(0, kGood.find("5,5,")), "1 rows, the chunk has 2"},  // the last row lost
      {kGood + "6,7,ok,1,1\n", "line 4: more rows"},                     // a row too many
      {with("\"failure", "\"fail\"ure"), "line 3: a broken quoted cell"},
  };
  for (const auto& [text, words] : cases) {
    const std::string why = check_part(text, expected());
    EXPECT_NE(why.find(words), std::string::npos) << "text: " << text << "\nwhy: " << why;
  }
}

TEST(SweepParts, SplitCsvLineFollowsRfc4180) {
  std::vector<std::string> cells;
  ASSERT_TRUE(split_csv_line("a,\"b,c\",\"d\"\"e\",", &cells));
  EXPECT_EQ(cells, (std::vector<std::string>{"a", "b,c", "d\"e", ""}));
  EXPECT_FALSE(split_csv_line("a,\"b", &cells));
}

}  // namespace
}  // namespace paa
