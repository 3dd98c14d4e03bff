// display_units.cpp: the unit tables of studies/display_units.h.
#include "studies/display_units.h"

#include <array>
#include <utility>

#include "core/check.h"
#include "core/parameters.h"
#include "optim/design_problem.h"

namespace paa {
namespace {

struct FigureSpec {
  const char* name;
  const char* unit;  // SI
  FigureGoal goal;
};

// Every figure of figure_columns() (studies/summary.h) and of summary.json.
constexpr std::array<FigureSpec, 23> kFigures{{
    {"stroke_used", "m", FigureGoal::kLower},
    {"peak_deceleration", "m/s^2", FigureGoal::kLower},
    {"peak_force", "N", FigureGoal::kLower},
    {"peak_gas_force", "N", FigureGoal::kLower},
    {"min_force", "N", FigureGoal::kNone},
    {"rebound_speed", "m/s", FigureGoal::kLower},
    {"dissipated_energy", "J", FigureGoal::kHigher},
    {"absorbed_fraction", "-", FigureGoal::kHigher},
    {"force_stroke_efficiency", "-", FigureGoal::kHigher},
    {"bottomed_out", "-", FigureGoal::kNone},
    {"peak_pressure", "Pa", FigureGoal::kLower},
    {"peak_pressure_C", "Pa", FigureGoal::kLower},
    {"peak_pressure_D", "Pa", FigureGoal::kLower},
    {"peak_temperature_C", "K", FigureGoal::kLower},
    {"peak_temperature_D", "K", FigureGoal::kLower},
    {"energy_per_cycle_mean", "J", FigureGoal::kHigher},
    {"work_to_stop", "J", FigureGoal::kNone},
    {"contact_time", "s", FigureGoal::kNone},
    {"speed_at_end_stop", "m/s", FigureGoal::kLower},
    {"valve_switches", "-", FigureGoal::kLower},
    {"steps", "-", FigureGoal::kNone},
    {"rhs_evaluations", "-", FigureGoal::kNone},
    {"rejected_steps", "-", FigureGoal::kNone},
}};

const FigureSpec* find_figure(std::string_view figure) {
  for (const FigureSpec& f : kFigures) {
    if (figure == f.name) return &f;
  }
  // energy_cycle_1 .. energy_cycle_N (a kinematic drive's cycles): the energy per cycle.
  static constexpr FigureSpec kCycle{"energy_cycle_<n>", "J", FigureGoal::kHigher};
  if (figure.rfind("energy_cycle_", 0) == 0) return &kCycle;
  return nullptr;
}

const FigureSpec& figure_spec(std::string_view figure) {
  const FigureSpec* f = find_figure(figure);
  PAA_CHECK(f != nullptr, "a figure without a unit in studies/display_units.cpp");
  return *f;
}

}  // namespace

std::string figure_si_unit(std::string_view figure) { return figure_spec(figure).unit; }

DisplayUnit display_unit(std::string_view si_unit) {
  // Assumption: the ranges of the absorber (MODEL.md table) read best in these units: pressures
  // of 1e5..2e6 Pa as 100..2000 kPa, valve areas of 1e-6 m^2 as 1 mm^2, chamber volumes of
  // 1e-4 m^3 as 100 cm^3, strokes of 0.1 m as 100 mm, decelerations in g.
  static const std::array<std::pair<const char*, DisplayUnit>, 5> kTable{{
      {"Pa", {"kPa", 1e-3}},
      {"m^2", {"mm^2", 1e6}},
      {"m^3", {"cm^3", 1e6}},
      {"m", {"mm", 1e3}},
      {"m/s^2", {"g", 1.0 / kStandardGravity}},
  }};
  for (const auto& [si, shown] : kTable) {
    if (si_unit == si) return shown;
  }
  return {std::string(si_unit), 1.0};
}

DisplayUnit figure_display(std::string_view figure) { return display_unit(figure_si_unit(figure)); }

DisplayUnit parameter_display(std::string_view key) { return display_unit(parameter_unit(key)); }

std::string with_unit(std::string_view name, std::string_view unit) {
  return std::string(name) + " [" + std::string(unit) + "]";
}

FigureGoal figure_goal(std::string_view figure) { return figure_spec(figure).goal; }

}  // namespace paa
