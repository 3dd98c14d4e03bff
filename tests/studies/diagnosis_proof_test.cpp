// Tests of studies/diagnosis_proof.h: the proof as a job on its cheapest set (no effect), with
// a store that keeps the recordings in memory; the whole proof is `paa diagnosis-proof`
// (results/diagnosis/proof.md).
#include "studies/diagnosis_proof.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace paa {
namespace {

// Hands the made recordings straight to the diagnosis, counting what it was given.
class MemoryStore : public ProofRecordingStore {
 public:
  std::vector<Recording> hand_over(const std::string& set,
                                   const std::vector<Recording>& made) override {
    sets.push_back(set);
    recordings += made.size();
    return made;
  }
  std::vector<std::string> sets;
  size_t recordings = 0;
};

TEST(DiagnosisProof, RunsTheWantedSetThroughTheStoreAndComparesItWithItsTruth) {
  ProofSpec spec;
  spec.seed = 7;
  spec.effects = "none_friction";
  MemoryStore store;
  JobContext ctx;
  ctx.threads = 2;
  std::vector<std::string> log;
  ctx.log = [&log](const std::string& line) { log.push_back(line); };
  const ProofResult r = run_proof(spec, store, ctx);
  ASSERT_EQ(r.sets.size(), 1u);
  EXPECT_EQ(store.sets, std::vector<std::string>{"none_friction"});
  EXPECT_EQ(store.recordings, 4u);  // the four tests of every set
  const ProofSetResult& s = r.sets[0];
  // Set k (here the second, none_friction) is seeded with seed + k.
  EXPECT_EQ(s.seed, 8u);
  EXPECT_TRUE(s.truth.empty());
  EXPECT_DOUBLE_EQ(s.true_friction, 18.0);
  EXPECT_EQ(s.correct, s.named.empty() && !s.report.unexplained);
  EXPECT_EQ(r.correct, s.correct ? 1 : 0);
  EXPECT_EQ(r.threads, 2u);
  EXPECT_DOUBLE_EQ(r.worst_seconds, s.report.seconds);
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.front(), "== set none_friction (seed 8)");
}

TEST(DiagnosisProof, AnUnknownSetIsRefusedBeforeAnyWork) {
  ProofSpec spec;
  spec.effects = "none,no_such_effect";
  EXPECT_THROW(check_proof_spec(spec), std::invalid_argument);
  MemoryStore store;
  EXPECT_THROW(run_proof(spec, store, JobContext{}), std::invalid_argument);
  EXPECT_TRUE(store.sets.empty());
  spec.effects = "none,seal_leakage+valve_delay";
  EXPECT_NO_THROW(check_proof_spec(spec));
  EXPECT_EQ(proof_set_names().front(), "none");
}

}  // namespace
}  // namespace paa
