// Tests of app/diagnosis_proof_report.h: proof.csv and proof.md of a hand-made ProofResult (the
// whole proof is `paa diagnosis-proof`; tests/app/command_outputs_test.cpp runs one set of it).
#include "app/diagnosis_proof_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/effects.h"
#include "core/text.h"

namespace paa {
namespace {

ProofResult two_sets() {
  ProofResult r;
  r.spec.seed = 5;
  r.spec.effects = "seal_leakage,valve_delay";
  r.threads = 2;
  ProofSetResult named;
  named.name = "seal_leakage";
  named.seed = 5;
  named.truth = {"seal_leakage"};
  named.named = {"seal_leakage", "channel_delay"};
  named.parameters.push_back({"seal_leakage", "leak_area", 8e-8, true, 9e-8, 1e-9});
  named.others.emplace_back("channel_delay.delay_F", 0.002);
  named.true_alpha = 25.0;
  named.true_friction = 15.0;
  named.max_error = 0.125;
  named.report.final_parameters = {{"heat_transfer_coefficient", 24.5}, {"friction", 15.5}};
  named.report.improvement = {{"F", 0.5}, {"p_C", 0.25}};
  named.report.seconds = 1.5;
  named.report.simulations = 1200;
  ProofSetResult missed;
  missed.name = "valve_delay";
  missed.seed = 6;
  missed.truth = {"valve_delay"};
  missed.parameters.push_back({"valve_delay", "delay", 3e-3, false, NAN, 0.0});
  missed.true_alpha = 25.0;
  missed.true_friction = 15.0;
  missed.max_error = 1.0;
  missed.report.unexplained = true;
  r.sets = {named, missed};
  r.correct = 0;
  r.worst_seconds = 1.5;
  return r;
}

TEST(DiagnosisProofReport, TheTablesShowFittedAgainstTrueAndTheMissedParameter) {
  const ProofResult r = two_sets();
  const std::vector<std::string> csv = text_lines(proof_csv(r));
  ASSERT_EQ(csv.size(), 3u);  // header + 2 sets
  EXPECT_EQ(csv[0].rfind("set,seed,true_effects,named_effects,correct,parameters,", 0), 0u);
  // Named effects joined by '+', sorted; the fitted value against the truth in percent; a
  // parameter of a named effect the truth does not have is "true 0"; alpha and the friction.
  EXPECT_NE(csv[1].find("seal_leakage,5,seal_leakage,channel_delay+seal_leakage,no,"),
            std::string::npos)
      << csv[1];
  EXPECT_NE(csv[1].find("seal_leakage.leak_area = 9e-08 +- 1e-09 (true 8e-08, +12.5 %); "
                        "channel_delay.delay_F = 0.002 (true 0); alpha = 24.5 (true 25); "
                        "friction = 15.5 (true 15)"),
            std::string::npos)
      << csv[1];
  // Not named: -100 %, the recalibrated values left empty when the diagnosis has none.
  EXPECT_NE(csv[2].find("valve_delay.delay = not named (true 0.003, -100.0 %); alpha = - (true "
                        "25); friction = - (true 15)"),
            std::string::npos)
      << csv[2];
  EXPECT_NE(csv[2].find(",1,0,0,0,0,0,,,yes,"), std::string::npos) << csv[2];
  const std::string md = proof_markdown(r, "out/proof");
  EXPECT_NE(md.find("Regenerate: `paa diagnosis-proof --out out/proof --seed 5 --effects "
                    "seal_leakage,valve_delay`"),
            std::string::npos);
  EXPECT_NE(md.find("**0 of 2 sets diagnosed correctly**"), std::string::npos);
  EXPECT_NE(md.find("1.5 s on this machine (2 threads)"), std::string::npos);
  EXPECT_NE(md.find("| valve_delay | none (unexplained left) | NO |"), std::string::npos) << md;
  EXPECT_NE(md.find("## What this does not prove (honest limits)"), std::string::npos);
}

// The limits section states each registry proof_limit with the run's figure: the error of the
// effect's fitted parameters on its own set (and the Coulomb friction's where the registry says
// they share a force), or that the set was not in the run.
TEST(DiagnosisProofReport, TheKnownLimitsCarryTheRunsFigures) {
  ProofResult r = two_sets();
  ProofSetResult viscous;
  viscous.name = "viscous_friction";
  viscous.truth = {"viscous_friction"};
  viscous.named = {"viscous_friction"};
  viscous.parameters.push_back({"viscous_friction", "damping", 200.0, true, 210.0, 1.0});
  viscous.true_friction = 15.0;
  viscous.report.final_parameters = {{"friction", 12.0}};
  r.sets.push_back(viscous);
  const std::string md = proof_markdown(r, "out/proof");
  EXPECT_NE(md.find("- viscous_friction: its model-form bias is larger than its formal "
                    "uncertainty: viscous_friction.damping comes out 5 % high in this run (and the "
                    "Coulomb friction 20 % low), because"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- piston_inertia: it is fitted with m times"), std::string::npos) << md;
  EXPECT_NE(md.find("blends: (piston_inertia was not among this run's sets). Its"),
            std::string::npos)
      << md;
  // Every effect with a limit is there, and no hand-written figure: a limit has one {}.
  for (const EffectSpec& e : kEffects) {
    if (!e.proof_limit) continue;
    EXPECT_NE(md.find(std::string("- ") + e.id + ": "), std::string::npos) << e.id;
    const std::string limit = e.proof_limit;
    EXPECT_EQ(limit.find("{}"), limit.rfind("{}")) << e.id;
    EXPECT_NE(limit.find("{}"), std::string::npos) << e.id;
  }
}

}  // namespace
}  // namespace paa
