// Tests of studies/diagnosis_fdr.h: the false-discovery study in its smallest size (one set of
// each kind), and two sets of the full study (20 + 20 sets, `paa diagnosis-fdr`,
// results/diagnosis/fdr.md) that once got a false name.
#include "studies/diagnosis_fdr.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/effects.h"

namespace paa {
namespace {

TEST(DiagnosisFdr, TwoSetsWithStandNuisancesGetNoFalseName) {
  FdrSpec spec;
  spec.sets = 1;
  spec.seed = 1;
  const FdrResult r = run_diagnosis_fdr(spec);
  ASSERT_EQ(r.sets.size(), 2u);
  // Set 1: no effect, 1 kHz stand; set 2: the registry's first effect id, also 1 kHz.
  EXPECT_TRUE(r.sets[0].true_effect.empty());
  EXPECT_EQ(r.sets[1].true_effect, effect_ids().front());
  EXPECT_EQ(r.sets[0].seed, 1u);
  EXPECT_EQ(r.sets[1].seed, 2u);
  EXPECT_DOUBLE_EQ(r.sets[0].row_rate, 1000.0);
  for (const FdrSetResult& s : r.sets) {
    EXPECT_EQ(s.false_names, 0) << s.name << ": " << s.nuisances;
    int named_false = 0;
    for (const std::string& id : s.named) named_false += id != s.true_effect ? 1 : 0;
    EXPECT_EQ(named_false, s.false_names) << s.name;
  }
  EXPECT_TRUE(r.sets[1].right_found) << r.sets[1].name;
}

// Sets k of the full study (20 + 20 sets, seed 1): each names its true effect and nothing else.
void expect_the_right_effect_alone(std::initializer_list<int> sets) {
  FdrSpec spec;
  spec.sets = 20;
  spec.seed = 1;
  for (int k : sets) {
    const FdrSetResult s = run_fdr_set(spec, k);
    EXPECT_EQ(s.false_names, 0) << s.name << ": " << fmt::format("{}", fmt::join(s.named, ", "));
    EXPECT_TRUE(s.right_found) << s.name;
  }
}

// Sets of the study (seed 1, 20 + 20 sets) where channel_delay was named beside the true
// effect: the 1 kHz viscous_friction_15, for a BIC gain of 116 on the recalibrated model that
// shaved 0.08 % off its located mismatch; and the 50 Hz dead_volume_16, which got it (0.2 ms
// delays at 20 ms rows) with the noise estimated on the model's residual (branch
// issue11-noise-residual). In the final model neither delay removes located mismatch:
// backward elimination drops it by the practical margin (studies/diagnosis.cpp,
// eliminate_backward).
TEST(DiagnosisFdr, AnEarlyDelayThatTheTrueEffectMadeUselessIsDropped) {
  expect_the_right_effect_alone({34, 35});
}

// The 50 Hz piston_inertia_08 (k = 27, seed 28): 1.5 kg, 30 N in the drive's 12.5 ms blends, one
// or two samples at each, never a window (15 rows, 0.3 s); the calibrated model leaves no
// decisive window. It is named on its short events (short_events: 26 samples in 13 runs, chi^2
// 183 -> 25 against a noise level of 59) and nothing else beside it. The 50 Hz seal_leakage_02
// (k = 21) names channel_delay first; on the final model the delay's short events stay beyond
// the noise (141 -> 51 against 40): they are not located and backward elimination drops it.
TEST(DiagnosisFdr, APistonInertiaOfOneOrTwoSamplesAnEventIsNamedOnItsShortEvents) {
  expect_the_right_effect_alone({27, 21});
}

}  // namespace
}  // namespace paa
