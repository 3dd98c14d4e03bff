// display_units.h: the units of the studies' figures and parameters, for machines (SI, in CSV
// headers as "name [unit]", the suite's convention: results/tradeoffs/tradeoffs.csv) and for
// people (engineering units on plot axes and in Markdown tables: kPa, mm^2, cm^3, mm, g).
//
// Contract:
// - figure_si_unit(): the SI unit of every figure a simulation reports (studies/summary.h
//   figure_columns: stroke_used "m", peak_deceleration "m/s^2", ..., energy_cycle_<n> "J",
//   counts "-"). A figure without a unit here is a programmer's error (ProgrammerError): a new
//   figure must be given one.
// - display_unit(): the unit a value of a given SI unit is shown in, and the factor
//   (displayed = scale * SI): Pa -> kPa, m^2 -> mm^2, m^3 -> cm^3, m -> mm, m/s^2 -> g
//   (9.80665 m/s^2, as every table of the suite: app/optimize_report.cpp); any other unit is
//   shown as it is (N, m/s, J, K, -, ...).
// - figure_goal(): which way a figure is better, for "the best feasible point" of a study.
#pragma once

#include <string>
#include <string_view>

namespace paa {

struct DisplayUnit {
  std::string unit;    // "kPa", "mm^2", "g", "N", "-"
  double scale = 1.0;  // [-] displayed value = scale * SI value
};

// The SI unit of a figure ("m", "m/s^2", "N", "Pa", "K", "J", "s", "-").
std::string figure_si_unit(std::string_view figure);

// The display unit of a value in `si_unit`.
DisplayUnit display_unit(std::string_view si_unit);
// The display unit of a figure (display_unit(figure_si_unit(f))) and of a parameter key
// (core/parameters.h parameter_unit).
DisplayUnit figure_display(std::string_view figure);
DisplayUnit parameter_display(std::string_view key);

// "name [unit]" (a CSV header cell, an axis label).
std::string with_unit(std::string_view name, std::string_view unit);

// Which way a figure is better: lower (stroke, deceleration, force, pressure, temperature,
// rebound, switches), higher (dissipated energy, absorbed fraction, force-stroke efficiency,
// energy per cycle), or neither (bottomed_out, the integrator's step counts).
enum class FigureGoal { kLower, kHigher, kNone };
FigureGoal figure_goal(std::string_view figure);

}  // namespace paa
