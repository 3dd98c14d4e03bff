// diagnosis_regression_test.cpp: the diagnosis's two studies against their committed results
// (issue 10: every study gets a regression test against results/). A few sets of each are made
// and diagnosed again with the committed command's seed, written by the same writers, and every
// cell of their rows must be the committed one: results/diagnosis/proof.csv (`paa
// diagnosis-proof --seed 1`) and results/diagnosis/fdr.csv (`paa diagnosis-fdr --sets 20 --seed
// 1`). Only the cost columns (seconds, simulations) are left out. A change of the diagnosis that
// moves an answer fails here until results/ is regenerated (scripts/regenerate-results.sh) and
// the difference explained.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "app/diagnosis_fdr_report.h"
#include "app/diagnosis_proof_report.h"
#include "core/recording.h"
#include "core/text.h"
#include "studies/diagnosis_fdr.h"
#include "studies/diagnosis_proof.h"
#include "tests/test_support.h"

namespace paa {
namespace {

// The rows of a CSV text by their first cell, each as header -> cell.
using Row = std::map<std::string, std::string>;
std::map<std::string, Row> rows_by_set(const std::string& csv) {
  const std::vector<std::string> lines = text_lines(csv);
  std::map<std::string, Row> out;
  std::vector<std::string> header, cells;
  if (lines.empty() || !split_csv_line(lines[0], &header)) return out;
  for (size_t l = 1; l < lines.size(); ++l) {
    if (lines[l].empty()) continue;
    EXPECT_TRUE(split_csv_line(lines[l], &cells)) << lines[l];
    EXPECT_EQ(cells.size(), header.size()) << lines[l];
    Row row;
    for (size_t i = 0; i < cells.size() && i < header.size(); ++i) row[header[i]] = cells[i];
    out[cells.at(0)] = row;
  }
  return out;
}

// The cost columns, which depend on the machine (seconds) and on work saved, not on the answer.
bool is_cost(const std::string& column) {
  return column.rfind("seconds", 0) == 0 || column.rfind("simulations", 0) == 0;
}

void expect_rows_committed(const std::string& fresh_csv, const std::string& committed_file,
                           const std::vector<std::string>& sets) {
  const std::map<std::string, Row> fresh = rows_by_set(fresh_csv);
  const std::map<std::string, Row> committed =
      rows_by_set(testing::read_text(testing::source_path(committed_file)));
  for (const std::string& set : sets) {
    ASSERT_TRUE(fresh.count(set)) << set;
    ASSERT_TRUE(committed.count(set)) << committed_file << " has no row " << set;
    int compared = 0;
    for (const auto& [column, cell] : committed.at(set)) {
      if (is_cost(column)) continue;
      ASSERT_TRUE(fresh.at(set).count(column)) << set << ": no column " << column;
      EXPECT_EQ(fresh.at(set).at(column), cell)
          << committed_file << ", set " << set << ", column " << column;
      ++compared;
    }
    EXPECT_GE(compared, 5) << set;
  }
}

TEST(DiagnosisRegression, ProofSetsGiveTheCommittedRows) {
  // The no-effect set and viscous_friction (1 kHz, the two cheapest), seeded as in the whole
  // proof (set k uses seed + k over proof_set_names()).
  ProofSpec spec;
  spec.seed = 1;
  spec.effects = "none,viscous_friction";
  // As the command line's store: written as CSV and read back by the strict reader, so that
  // the diagnosis sees the committed run's rounded recordings.
  class FolderStore : public ProofRecordingStore {
   public:
    std::vector<Recording> hand_over(const std::string& set,
                                     const std::vector<Recording>& made) override {
      const std::string dir = testing::fresh_dir("proof_regression_" + set).string();
      for (const Recording& r : made) write_recording(r, dir);
      return load_recording_set(dir);
    }
  } store;
  JobContext ctx;
  ctx.threads = 2;
  const ProofResult r = run_proof(spec, store, ctx);
  ASSERT_EQ(r.sets.size(), 2u);
  expect_rows_committed(proof_csv(r), "results/diagnosis/proof.csv", {"none", "viscous_friction"});
}

TEST(DiagnosisRegression, FalseDiscoverySetsGiveTheCommittedRows) {
  // Of the committed 20 + 20 sets: a 50 Hz no-effect set, a 50 Hz and a 1 kHz single-effect set
  // (set k of run_fdr_set, as run_diagnosis_fdr makes them).
  FdrSpec spec;
  spec.sets = 20;
  spec.seed = 1;
  spec.threads = 2;
  FdrResult r;
  r.spec = spec;
  for (int k : {1, 25, 30}) r.sets.push_back(run_fdr_set(spec, k));
  ASSERT_EQ(r.sets[0].name, "none_02");
  ASSERT_EQ(r.sets[1].name, "dead_volume_06");
  ASSERT_EQ(r.sets[2].name, "channel_delay_11");
  expect_rows_committed(fdr_csv(r), "results/diagnosis/fdr.csv",
                        {"none_02", "dead_volume_06", "channel_delay_11"});
}

}  // namespace
}  // namespace paa
