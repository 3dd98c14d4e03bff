// device.cpp: chamber geometry derived from a Device, and the programmer-error check of a Device
// built in code (MODEL.md sections 1-2). User input is checked with file and key names in
// config.cpp before it reaches here.
#include "core/device.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace paa {

ChamberGeometry chamber_geometry(const Device& device, const EffectValues& effects) {
  // The dead_volume effect (core/effects.h: its hook is the geometry).
  constexpr int kDeadC = effect_parameter("dead_volume.volume_C");
  constexpr int kDeadD = effect_parameter("dead_volume.volume_D");
  ChamberGeometry g;
  g.A1 = device.geometry.piston_area;
  g.A2 = device.geometry.rod_area;
  g.AD = g.A1 - g.A2;                                   // annulus of chamber D
  g.VC0 = device.geometry.volume_C0 + effects[kDeadC];  // eq (8) at z = 0
  g.VD0 = device.geometry.volume_D0 + effects[kDeadD];  // eq (9) at z = 0
  g.bore = device.geometry.bore;
  g.rod_diameter = std::sqrt(4.0 * g.A2 / std::numbers::pi);  // d_r = sqrt(4 A2 / pi)
  return g;
}

namespace {

// Each check is written so that NaN fails it.
std::string must(bool ok, const char* name, double value, const char* rule) {
  return ok ? std::string() : fmt::format("{} = {}: {}", name, value, rule);
}

}  // namespace

std::string validate(const Device& d) {
  const Geometry& g = d.geometry;
  const struct {
    bool ok;
    const char* name;
    double value;
    const char* rule;
  } rules[] = {
      {g.bore > 0 && std::isfinite(g.bore), "geometry.bore", g.bore, "must be > 0"},
      {g.piston_area > 0 && std::isfinite(g.piston_area), "geometry.piston_area", g.piston_area,
       "must be > 0"},
      {g.rod_area > 0, "geometry.rod_area", g.rod_area, "must be > 0"},
      {g.rod_area < g.piston_area, "geometry.rod_area", g.rod_area, "must be < piston_area"},
      {g.volume_C0 > 0 && std::isfinite(g.volume_C0), "geometry.volume_C0", g.volume_C0,
       "must be > 0"},
      {g.volume_D0 > 0 && std::isfinite(g.volume_D0), "geometry.volume_D0", g.volume_D0,
       "must be > 0"},
      {g.stroke > 0 && std::isfinite(g.stroke), "geometry.stroke", g.stroke, "must be > 0"},
      {g.volume_C0 - g.piston_area * g.stroke > 0, "geometry.stroke", g.stroke,
       "piston_area * stroke >= volume_C0: the stroke empties chamber C"},
      {d.valve_area >= 0 && std::isfinite(d.valve_area), "valve_area", d.valve_area,
       "must be >= 0"},
      {d.discharge_coefficient > 0 && d.discharge_coefficient <= 1, "discharge_coefficient",
       d.discharge_coefficient, "must be in (0, 1]"},
      {d.friction >= 0 && std::isfinite(d.friction), "friction", d.friction, "must be >= 0"},
      {d.heat_transfer_coefficient >= 0 && std::isfinite(d.heat_transfer_coefficient),
       "heat_transfer_coefficient", d.heat_transfer_coefficient, "must be >= 0"},
      {d.gas.R > 0 && std::isfinite(d.gas.R), "gas.R", d.gas.R, "must be > 0"},
      {d.gas.cv > 0 && std::isfinite(d.gas.cv), "gas.cv", d.gas.cv, "must be > 0"},
      {d.gas.cp > 0 && std::isfinite(d.gas.cp), "gas.cp", d.gas.cp, "must be > 0"},
      {d.gas.kappa > 1 && std::isfinite(d.gas.kappa), "gas.kappa", d.gas.kappa, "must be > 1"},
      {d.ambient.pressure > 0 && std::isfinite(d.ambient.pressure), "ambient.pressure",
       d.ambient.pressure, "must be > 0"},
      {d.ambient.temperature > 0 && std::isfinite(d.ambient.temperature), "ambient.temperature",
       d.ambient.temperature, "must be > 0"},
  };
  for (const auto& r : rules) {
    if (!r.ok) return must(false, r.name, r.value, r.rule);
  }
  return {};
}

}  // namespace paa
