// evaluation_text_test.cpp: a SpeedEvaluation as text (optim/evaluation_text.h), the record the
// evaluation log and the MPI ranks' messages share: a full record reads back to every field bit
// for bit (a simulated one and one of awkward values), a decision record to what the
// optimiser's decisions read, and a text that is not a record is refused.
#include "optim/evaluation_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace paa {
namespace {

// Every field, compared as bits (a double -0.0 is not 0.0 here).
void expect_same_bits(const SpeedEvaluation& a, const SpeedEvaluation& b) {
  auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  auto same_optional = [&](const std::optional<double>& x, const std::optional<double>& y) {
    return x.has_value() == y.has_value() && (!x || same(*x, *y));
  };
  EXPECT_TRUE(same(a.speed, b.speed));
  EXPECT_TRUE(same(a.force_ref, b.force_ref));
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.valve_switches, b.valve_switches);
  EXPECT_TRUE(same(a.margin_stroke, b.margin_stroke));
  EXPECT_TRUE(same(a.margin_deceleration, b.margin_deceleration));
  EXPECT_TRUE(same(a.margin_pressure, b.margin_pressure));
  EXPECT_TRUE(same(a.margin_switches, b.margin_switches));
  EXPECT_EQ(a.feasible, b.feasible);
  EXPECT_TRUE(same(a.required_margin, b.required_margin));
  EXPECT_TRUE(same(a.mean_absorbed, b.mean_absorbed));
  EXPECT_EQ(a.cases, b.cases);
  EXPECT_EQ(a.worst_case, b.worst_case);
  const ImpactFigures &f = a.figures, &g = b.figures;
  EXPECT_EQ(f.bottomed_out, g.bottomed_out);
  for (auto m : {&ImpactFigures::stroke_used, &ImpactFigures::peak_deceleration,
                 &ImpactFigures::peak_force, &ImpactFigures::peak_gas_force,
                 &ImpactFigures::rebound_speed, &ImpactFigures::dissipated_energy,
                 &ImpactFigures::absorbed_fraction, &ImpactFigures::force_stroke_efficiency,
                 &ImpactFigures::peak_pressure, &ImpactFigures::peak_temperature_C,
                 &ImpactFigures::peak_temperature_D, &ImpactFigures::work_to_stop,
                 &ImpactFigures::speed_at_end_stop, &ImpactFigures::contact_time})
    EXPECT_TRUE(same_optional(f.*m, g.*m));
}

TEST(EvaluationText, ASimulatedImpactReadsBackBitForBit) {
  DesignProblem p = default_design_problem();
  p.speeds = {3.0};
  const DesignEvaluator ev(p, 1);
  const SpeedEvaluation e = ev.evaluate_speed(initial_point(p), 3.0);
  ASSERT_TRUE(e.figures.peak_force.has_value());
  SpeedEvaluation back;
  ASSERT_TRUE(read_speed_evaluation(speed_evaluation_text(e, true), true, &back));
  expect_same_bits(e, back);
}

TEST(EvaluationText, AwkwardValuesAndUndefinedFiguresReadBackBitForBit) {
  SpeedEvaluation e;
  e.speed = 0.1 + 0.2;
  e.force_ref = 5e-324;  // the smallest subnormal
  e.status = Status::kTooManySwitches;
  e.outcome = Outcome::kBottomedOut;
  e.valve_switches = 2010;
  e.margin_stroke = -0.0;
  e.margin_deceleration = -1.0;
  e.margin_pressure = 1.0 / 3.0;
  e.margin_switches = -1.0;
  e.feasible = false;
  e.required_margin = 1e-4;
  e.mean_absorbed = 0.97812345678901234;
  e.cases = 7;
  e.worst_case = {6, 0, 3, 1};
  e.figures.bottomed_out = true;
  e.figures.speed_at_end_stop = 2.5e-300;
  e.figures.peak_force = -2.5e300;
  SpeedEvaluation back;
  back.figures.stroke_used = 1.0;  // undefined in e: must come back undefined
  ASSERT_TRUE(read_speed_evaluation(speed_evaluation_text(e, true), true, &back));
  expect_same_bits(e, back);
}

TEST(EvaluationText, ADecisionRecordKeepsWhatTheDecisionsRead) {
  SpeedEvaluation e;
  e.speed = 2.0;
  e.status = Status::kOk;
  e.feasible = true;
  e.margin_stroke = 0.25;
  e.margin_deceleration = 0.125;
  e.margin_pressure = 0.5;
  e.margin_switches = 0.9;
  e.required_margin = 1e-4;
  e.figures.stroke_used = 0.07;
  e.figures.peak_pressure = 2e6;
  const std::string text = speed_evaluation_text(e, false);
  SpeedEvaluation back;
  ASSERT_TRUE(read_speed_evaluation(text, false, &back));
  EXPECT_EQ(back.violation(), e.violation());
  EXPECT_EQ(back.margin_deceleration, e.margin_deceleration);
  EXPECT_TRUE(back.figures.stroke_used.has_value());
  EXPECT_TRUE(std::isnan(*back.figures.stroke_used));  // defined, its value not held
  EXPECT_FALSE(back.figures.peak_deceleration.has_value());
  // A decision record is not a full one, nor the reverse.
  EXPECT_FALSE(read_speed_evaluation(text, true, &back));
  EXPECT_FALSE(read_speed_evaluation(speed_evaluation_text(e, true), false, &back));
}

TEST(EvaluationText, ATextThatIsNotARecordIsRefused) {
  SpeedEvaluation back;
  EXPECT_FALSE(read_speed_evaluation("", true, &back));
  std::string text = speed_evaluation_text(SpeedEvaluation{}, true);
  EXPECT_TRUE(read_speed_evaluation(text, true, &back));
  EXPECT_FALSE(read_speed_evaluation(text + " 1", true, &back));
  // Status 9 is no Status.
  std::string bad = text;
  const size_t second = bad.find(' ', bad.find(' ') + 1);
  bad.replace(second + 1, 1, "9");
  EXPECT_FALSE(read_speed_evaluation(bad, true, &back));
  long v = 0;
  EXPECT_FALSE(read_long_field("1.5", 0, 10, &v));
  EXPECT_FALSE(read_long_field("11", 0, 10, &v));
  bool flag = false;
  EXPECT_FALSE(read_flag_field("2", &flag));
  double d = 0;
  EXPECT_FALSE(read_double_field("1e5x", &d));
  EXPECT_EQ(split_fields("a||b", '|').size(), 3u);
}

}  // namespace
}  // namespace paa
