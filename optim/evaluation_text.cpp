// evaluation_text.cpp: a SpeedEvaluation as text and back (evaluation_text.h).
#include "optim/evaluation_text.h"

#include <cmath>
#include <limits>
#include <optional>

#include "core/text.h"

namespace paa {
namespace {

constexpr int kStatusCount = 5, kOutcomeCount = 10;  // core/figures.h Status, Outcome

// The figures of a speed in the full record, in this order.
constexpr std::optional<double> ImpactFigures::*kFigures[] = {
    &ImpactFigures::stroke_used,        &ImpactFigures::peak_deceleration,
    &ImpactFigures::peak_force,         &ImpactFigures::peak_gas_force,
    &ImpactFigures::rebound_speed,      &ImpactFigures::dissipated_energy,
    &ImpactFigures::absorbed_fraction,  &ImpactFigures::force_stroke_efficiency,
    &ImpactFigures::peak_pressure,      &ImpactFigures::peak_temperature_C,
    &ImpactFigures::peak_temperature_D, &ImpactFigures::work_to_stop,
    &ImpactFigures::speed_at_end_stop,  &ImpactFigures::contact_time,
};
constexpr int kNumFigures = sizeof kFigures / sizeof kFigures[0];
static_assert(18 + kNumFigures == kSpeedFieldsFull);

std::string optional_text(const std::optional<double>& v) {
  return v ? format_number(*v) : std::string("_");
}

}  // namespace

// The fields of one speed, ' ' between them (evaluation_text.h).
std::string speed_evaluation_text(const SpeedEvaluation& s, bool full) {
  std::vector<std::string> f;
  if (full) {
    f = {format_number(s.speed),
         format_number(s.force_ref),
         std::to_string(static_cast<int>(s.status)),
         std::to_string(static_cast<int>(s.outcome)),
         std::to_string(s.valve_switches),
         format_number(s.margin_stroke),
         format_number(s.margin_deceleration),
         format_number(s.margin_pressure),
         format_number(s.margin_switches),
         s.feasible ? "1" : "0",
         format_number(s.required_margin),
         format_number(s.mean_absorbed),
         std::to_string(s.cases)};
    for (int w : s.worst_case) f.push_back(std::to_string(w));
    f.push_back(s.figures.bottomed_out ? "1" : "0");
    for (auto member : kFigures) f.push_back(optional_text(s.figures.*member));
  } else {
    // What the local stage's constraints and SpeedEvaluation::violation() read: the margins,
    // which figures are defined (1 or _), and the speed at the end stop.
    const ImpactFigures& g = s.figures;
    f = {format_number(s.speed),
         std::to_string(static_cast<int>(s.status)),
         s.feasible ? "1" : "0",
         g.bottomed_out ? "1" : "0",
         format_number(s.margin_stroke),
         format_number(s.margin_deceleration),
         format_number(s.margin_pressure),
         format_number(s.margin_switches),
         format_number(s.required_margin),
         g.stroke_used ? "1" : "_",
         g.peak_deceleration ? "1" : "_",
         g.peak_pressure ? "1" : "_",
         optional_text(g.speed_at_end_stop)};
  }
  std::string out;
  for (const std::string& x : f) out += (out.empty() ? "" : " ") + x;
  return out;
}

std::vector<std::string_view> split_fields(std::string_view text, char sep) {
  std::vector<std::string_view> out;
  size_t at = 0;
  for (size_t next; (next = text.find(sep, at)) != std::string_view::npos; at = next + 1)
    out.push_back(text.substr(at, next - at));
  out.push_back(text.substr(at));
  return out;
}

// Strict readers of one field; false for a field that does not read.
bool read_double_field(std::string_view t, double* v) {
  return parse_decimal(t, v) == DecimalStatus::kOk;
}
bool read_long_field(std::string_view t, long lo, long hi, long* v) {
  double d = 0;
  if (!read_double_field(t, &d) || d != std::floor(d) || d < lo || d > hi) return false;
  *v = static_cast<long>(d);
  return true;
}
bool read_flag_field(std::string_view t, bool* v) {
  if (t != "0" && t != "1") return false;
  *v = t == "1";
  return true;
}
namespace {

bool read_optional(std::string_view t, std::optional<double>* v) {
  if (t == "_") {
    v->reset();
    return true;
  }
  double d = 0;
  if (!read_double_field(t, &d)) return false;
  *v = d;
  return true;
}
// A defined figure the log does not hold (decision fields: "1").
bool read_defined(std::string_view t, std::optional<double>* v) {
  if (t == "_") {
    v->reset();
    return true;
  }
  if (t != "1") return false;
  *v = std::numeric_limits<double>::quiet_NaN();
  return true;
}

}  // namespace

bool read_speed_evaluation(std::string_view text, bool full, SpeedEvaluation* s) {
  const std::vector<std::string_view> f = split_fields(text, ' ');
  if (static_cast<int>(f.size()) != (full ? kSpeedFieldsFull : kSpeedFieldsDecision)) return false;
  long status = 0, outcome = 0;
  if (!full) {
    bool ok =
        read_double_field(f[0], &s->speed) && read_long_field(f[1], 0, kStatusCount - 1, &status) &&
        read_flag_field(f[2], &s->feasible) && read_flag_field(f[3], &s->figures.bottomed_out) &&
        read_double_field(f[4], &s->margin_stroke) &&
        read_double_field(f[5], &s->margin_deceleration) &&
        read_double_field(f[6], &s->margin_pressure) &&
        read_double_field(f[7], &s->margin_switches) &&
        read_double_field(f[8], &s->required_margin) &&
        read_defined(f[9], &s->figures.stroke_used) &&
        read_defined(f[10], &s->figures.peak_deceleration) &&
        read_defined(f[11], &s->figures.peak_pressure) &&
        read_optional(f[12], &s->figures.speed_at_end_stop);
    s->status = static_cast<Status>(status);
    return ok;
  }
  long switches = 0, cases = 0;
  std::array<long, 4> worst{};
  bool ok = read_double_field(f[0], &s->speed) && read_double_field(f[1], &s->force_ref) &&
            read_long_field(f[2], 0, kStatusCount - 1, &status) &&
            read_long_field(f[3], 0, kOutcomeCount - 1, &outcome) &&
            read_long_field(f[4], 0, std::numeric_limits<int>::max(), &switches) &&
            read_double_field(f[5], &s->margin_stroke) &&
            read_double_field(f[6], &s->margin_deceleration) &&
            read_double_field(f[7], &s->margin_pressure) &&
            read_double_field(f[8], &s->margin_switches) && read_flag_field(f[9], &s->feasible) &&
            read_double_field(f[10], &s->required_margin) &&
            read_double_field(f[11], &s->mean_absorbed) &&
            read_long_field(f[12], 1, std::numeric_limits<int>::max(), &cases) &&
            read_flag_field(f[17], &s->figures.bottomed_out);
  for (int k = 0; k < 4 && ok; ++k)
    ok = read_long_field(f[13 + k], 0, std::numeric_limits<int>::max(), &worst[k]);
  for (int k = 0; k < kNumFigures && ok; ++k)
    ok = read_optional(f[18 + k], &(s->figures.*kFigures[k]));
  s->status = static_cast<Status>(status);
  s->outcome = static_cast<Outcome>(outcome);
  s->valve_switches = switches;
  s->cases = static_cast<int>(cases);
  for (int k = 0; k < 4; ++k) s->worst_case[k] = static_cast<int>(worst[k]);
  return ok;
}

}  // namespace paa
