// diagnosis_real_regression_test.cpp: the real bench recording's committed results
// (results/diagnosis/real, scripts/diagnosis-real.sh) against the replays that made them (issue
// 10: every study gets a regression test against results/; issue 11: the calibrated model is a
// file that holds out of sample). The committed calibrated.toml of the whole recording and of its
// first half are replayed on the recordings the script made them from (the whole MBARI recording,
// and its second half cut the script's way), and the replay's RMSE per channel, its fitted
// initial temperatures and chi^2 must be the committed summary.json's. The recordings' hashes
// are checked first, so that a failure says whether the data or the model moved. Skipped when
// the shared data (../shared/data/mbari) is not beside the source tree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/config.h"
#include "core/recording.h"
#include "core/text.h"
#include "studies/diagnosis.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

const char* const kStem = "FrictionIDMovesWithBiasCurr";

fs::path mbari_dir() { return testing::source_path("../shared/data/mbari"); }

std::string digits17(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

nlohmann::json committed_summary(const std::string& folder) {
  return nlohmann::json::parse(testing::read_text(
      testing::source_path("results/diagnosis/real/" + folder + "/summary.json")));
}

// A figure against its committed value. Assumed tolerance 1e-9 relative: the same source gives
// the same bits on one compiler, but results/ may come from another build type or compiler than
// the test's (Release against the sanitizer build), which can move the last digits of a
// 20 000-step replay; a change of the model or of the replay moves them by far more.
bool near(double fresh, double was) {
  return std::abs(fresh - was) <= 1e-9 * std::max(1.0, std::abs(was));
}

// The replay's figures against the committed ones.
void expect_committed(const ReplayResult& r, const nlohmann::json& committed) {
  ASSERT_TRUE(r.ok) << r.failure;
  int compared = 0;
  for (const char* key : {"rmse", "fitted", "noise"}) {
    const std::map<std::string, double>& fresh = std::string(key) == "rmse"     ? r.rmse
                                                 : std::string(key) == "fitted" ? r.fitted
                                                                                : r.noise;
    ASSERT_EQ(fresh.size(), committed.at(key).size()) << key;
    for (const auto& [name, value] : committed.at(key).items()) {
      ASSERT_TRUE(fresh.count(name)) << key << " has no " << name;
      EXPECT_TRUE(near(fresh.at(name), value.get<double>()))
          << key << "." << name << ": " << digits17(fresh.at(name)) << " against committed "
          << digits17(value.get<double>());
      ++compared;
    }
  }
  EXPECT_TRUE(near(r.chi2, committed.at("chi2").get<double>()))
      << "chi2 " << digits17(r.chi2) << " against committed "
      << digits17(committed.at("chi2").get<double>());
  EXPECT_EQ(r.fit_status, committed.at("fit_status").get<std::string>());
  EXPECT_GE(compared, 4);
}

// The committed recording hash of a replay (its provenance), to check the test's input is the
// script's.
void expect_same_recording(const Recording& rec, const nlohmann::json& committed) {
  const nlohmann::json& files = committed.at("provenance").at("recordings").at(0);
  EXPECT_EQ(rec.csv_hash, files.at("hash").get<std::string>())
      << rec.csv_path << " is not the recording results/ were made from";
  EXPECT_EQ(rec.toml_hash, files.at("toml_hash").get<std::string>()) << rec.toml_path;
}

Config committed_model(const std::string& folder) {
  return load_config(
      testing::source_path("results/diagnosis/real/" + folder + "/calibrated.toml").string());
}

TEST(DiagnosisRealRegression, WholeRecordingReplaysToTheCommittedFit) {
  const fs::path csv = mbari_dir() / (std::string(kStem) + ".csv");
  if (!fs::exists(csv)) GTEST_SKIP() << "no MBARI recording at " << mbari_dir();
  const nlohmann::json committed = committed_summary("whole_replay");
  const Recording rec = load_recording(csv.string());
  expect_same_recording(rec, committed);
  expect_committed(replay_recording(committed_model("whole"), rec, DiagnosisOptions{}), committed);
}

// scripts/diagnosis-real.sh's halves: the header and the rows with t < 200 s (first) or
// t >= 200 s (second) (awk's numeric $1 on the row text, kept as it is); the first half keeps
// the toml, the second has its [initial] pressures set to its first row's (sed on the lines
// "pressure = ", "pressure_C = ", "pressure_D = " of that table).
void write_half(const fs::path& dir, bool second) {
  const std::string csv = testing::read_text(mbari_dir() / (std::string(kStem) + ".csv"));
  std::string rows, first_row;
  bool header = true;
  for (const std::string& line : text_lines(csv)) {
    if (line.empty()) continue;
    if (!header && (std::strtod(line.c_str(), nullptr) < 200.0) == second) continue;
    if (!header && first_row.empty()) first_row = line;
    rows += line + "\n";
    header = false;
  }
  ASSERT_FALSE(first_row.empty());
  std::vector<std::string> cells;
  ASSERT_TRUE(split_csv_line(first_row, &cells));
  ASSERT_EQ(cells.size(), 4u);  // t, z, p_C, p_D
  const std::string& pc = cells[2];
  const std::string& pd = cells[3];
  std::string toml;
  bool initial = false;
  for (const std::string& line :
       text_lines(testing::read_text(mbari_dir() / (std::string(kStem) + ".toml")))) {
    std::string out = line;
    if (!line.empty() && line[0] == '[') initial = line.rfind("[initial]", 0) == 0;
    if (second && initial && line.rfind("pressure = ", 0) == 0)
      out = "pressure = " + pc + "  # both chambers; per-chamber below";
    else if (second && initial && line.rfind("pressure_C = ", 0) == 0)
      out = "pressure_C = " + pc;
    else if (second && initial && line.rfind("pressure_D = ", 0) == 0)
      out = "pressure_D = " + pd;
    toml += out + "\n";
  }
  const std::string stem = std::string(kStem) + (second ? "_second" : "_first");
  testing::write_file(dir / (stem + ".csv"), rows);
  testing::write_file(dir / (stem + ".toml"), toml);
}

// The first half diagnosed as the script does (`paa diagnose --threads 2`): the same effects
// with the same values, the same final RMSE and chi^2, the same verdict, as report.json.
TEST(DiagnosisRealRegression, FirstHalfDiagnosesToTheCommittedReport) {
  if (!fs::exists(mbari_dir() / (std::string(kStem) + ".csv")))
    GTEST_SKIP() << "no MBARI recording at " << mbari_dir();
  const fs::path dir = testing::fresh_dir("diagnosis_real_first_half");
  write_half(dir, false);
  const nlohmann::json committed = nlohmann::json::parse(
      testing::read_text(testing::source_path("results/diagnosis/real/first_half/report.json")));
  const std::vector<Recording> set = load_recording_set(dir.string());
  ASSERT_EQ(set.size(), 1u);
  EXPECT_EQ(set[0].csv_hash,
            committed.at("provenance").at("recordings").at(0).at("hash").get<std::string>());
  DiagnosisOptions opt;
  opt.threads = 2;
  const DiagnosisReport rep = diagnose(set, opt);
  EXPECT_EQ(rep.verdict, committed.at("verdict").get<std::string>());
  ASSERT_EQ(rep.effects.size(), committed.at("effects").size());
  for (size_t i = 0; i < rep.effects.size(); ++i) {
    const nlohmann::json& e = committed.at("effects").at(i);
    EXPECT_EQ(rep.effects[i].id, e.at("id").get<std::string>());
    ASSERT_EQ(rep.effects[i].parameters.size(), e.at("parameters").size()) << rep.effects[i].id;
    for (const auto& [name, value] : e.at("parameters").items()) {
      ASSERT_TRUE(rep.effects[i].parameters.count(name)) << rep.effects[i].id << "." << name;
      EXPECT_TRUE(near(rep.effects[i].parameters.at(name), value.get<double>()))
          << rep.effects[i].id << "." << name << ": "
          << digits17(rep.effects[i].parameters.at(name)) << " against committed "
          << digits17(value.get<double>());
    }
  }
  for (const auto& [channel, value] : committed.at("final").at("rmse").items()) {
    ASSERT_TRUE(rep.final_rmse.count(channel)) << channel;
    EXPECT_TRUE(near(rep.final_rmse.at(channel), value.get<double>()))
        << "final rmse " << channel << ": " << digits17(rep.final_rmse.at(channel));
  }
  EXPECT_TRUE(near(rep.final_chi2, committed.at("statistics").at("final_chi2").get<double>()));
}

TEST(DiagnosisRealRegression, FirstHalfModelPredictsTheSecondHalfAsCommitted) {
  if (!fs::exists(mbari_dir() / (std::string(kStem) + ".csv")))
    GTEST_SKIP() << "no MBARI recording at " << mbari_dir();
  const fs::path dir = testing::fresh_dir("diagnosis_real_second_half");
  write_half(dir, true);
  const Recording rec = load_recording((dir / (std::string(kStem) + "_second.csv")).string());
  const Config model = committed_model("first_half");
  {
    SCOPED_TRACE("second_half_replay (the first half's acquisition)");
    const nlohmann::json committed = committed_summary("second_half_replay");
    expect_same_recording(rec, committed);
    expect_committed(replay_recording(model, rec, DiagnosisOptions{}), committed);
  }
  {
    SCOPED_TRACE("second_half_replay_own_delay (its acquisition fitted on it)");
    const nlohmann::json committed = committed_summary("second_half_replay_own_delay");
    expect_same_recording(rec, committed);
    expect_committed(replay_recording(model, rec, DiagnosisOptions{}, true), committed);
  }
}

}  // namespace
}  // namespace paa
