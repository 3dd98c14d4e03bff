// parameters.cpp: the parameter registry (parameters.h states the contract).
//
// The ranges. Physical (error): what no pneumatic absorber of this kind has; chosen wide (a
// lab miniature to a crash buffer of a vehicle), but they exclude the values that make the
// model meaningless or a run endless (a stroke or speed of 5e-324, a temperature of 1e308, a
// pressure of 1e-308). Plausible (warning): the devices of the paper and of ordinary test
// stands; a value outside is possible, and the message names the unit it was probably meant in.
// Assumed ranges are marked where they are set below.
#include "core/parameters.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/check.h"
#include "core/effects.h"
#include "core/text.h"

namespace paa {

namespace {

using K = DriveKind;

constexpr double kInf = 1e300;  // "no upper bound" inside a range

// Units the value was probably given in.
const std::vector<UnitMistake> kLengthUnits = {{"mm", 1e-3}, {"cm", 1e-2}};
const std::vector<UnitMistake> kAreaUnits = {{"mm^2", 1e-6}, {"cm^2", 1e-4}};
const std::vector<UnitMistake> kVolumeUnits = {{"cm^3", 1e-6}, {"litres", 1e-3}, {"mm^3", 1e-9}};
const std::vector<UnitMistake> kPressureUnits = {{"bar", 1e5}, {"MPa", 1e6}, {"kPa", 1e3}};
const std::vector<UnitMistake> kTemperatureUnits = {{"degrees Celsius", 1.0, 273.15}};
const std::vector<UnitMistake> kTimeUnits = {{"ms", 1e-3}};
const std::vector<UnitMistake> kSpecificHeatUnits = {{"kJ/(kg K)", 1e3}};

std::string num(double v) { return fmt::format("{}", v); }
std::string short_num(double v) { return fmt::format("{:g}", v); }
std::string with_unit(double v, const std::string& unit) {
  return unit == "-" ? short_num(v) : short_num(v) + " " + unit;
}

[[noreturn]] void no_such_key(const char* key, const char* drives) {
  throw InputError(fmt::format("parameter {} needs [test] drive = {}", key, drives));
}

// One entry whose value is one field of a Config.
ParameterSpec field(const char* key, const char* unit, const char* meaning, ValueRange physical,
                    const char* physical_reason, ValueRange plausible,
                    std::vector<UnitMistake> mistakes, double& (*ref)(Config&)) {
  ParameterSpec p;
  p.key = key;
  p.unit = unit;
  p.meaning = meaning;
  p.physical = physical;
  p.physical_reason = physical_reason;
  p.plausible = plausible;
  p.mistakes = std::move(mistakes);
  p.ref = ref;
  return p;
}

// The same with custom accessors (a value that sets several fields, or depends on the drive).
ParameterSpec custom(ParameterSpec p, double (*getter)(const Config&),
                     void (*setter)(Config*, double)) {
  p.ref = nullptr;
  p.getter = getter;
  p.setter = setter;
  return p;
}

void add_geometry_and_losses(std::vector<ParameterSpec>* r) {
  // Geometry (MODEL.md 1).
  r->push_back(custom(
      field("device.bore", "m", "bore D", {1e-3, 1.0},
            "no absorber has a bore below 1 mm or above 1 m", {5e-3, 0.3}, kLengthUnits, nullptr),
      [](const Config& c) { return c.device.geometry.bore; },
      [](Config* c, double v) {
        // The piston area follows the bore (config.h: pi D^2 / 4) when it is set.
        c->device.geometry.bore = v;
        c->device.geometry.piston_area = std::numbers::pi * v * v / 4.0;
      }));
  r->push_back(field("device.piston_area", "m^2", "piston area A1", {1e-6, 1.0}, "1 mm^2 to 1 m^2",
                     {2e-5, 0.07}, kAreaUnits,
                     [](Config& c) -> double& { return c.device.geometry.piston_area; }));
  r->push_back(field("device.rod_area", "m^2", "rod cross-section A2", {1e-8, 1.0},
                     "0.01 mm^2 to 1 m^2", {1e-6, 0.05}, kAreaUnits,
                     [](Config& c) -> double& { return c.device.geometry.rod_area; }));
  r->push_back(field("device.volume_C0", "m^3", "volume of chamber C at z = 0", {1e-9, 1.0},
                     "1 mm^3 to 1 m^3", {1e-7, 0.05}, kVolumeUnits,
                     [](Config& c) -> double& { return c.device.geometry.volume_C0; }));
  r->push_back(field("device.volume_D0", "m^3", "volume of chamber D at z = 0", {1e-9, 1.0},
                     "1 mm^3 to 1 m^3", {1e-8, 0.05}, kVolumeUnits,
                     [](Config& c) -> double& { return c.device.geometry.volume_D0; }));
  // Plausible up to 3 m: real gas springs reach metres; the MBARI wave-energy buoy's two-chamber
  // nitrogen spring has a 2.03 m stroke (../shared/data/mbari/README.md, from osrf/mbari_wec_gz
  // buoy_tests/worlds/TestMachine.sdf); 3 m is an assumed margin above it. (Up to 1 m gave that
  // real device a misleading "given in cm?" warning.)
  r->push_back(field("device.stroke", "m", "usable stroke s", {1e-4, 10.0}, "0.1 mm to 10 m",
                     {5e-3, 3.0}, kLengthUnits,
                     [](Config& c) -> double& { return c.device.geometry.stroke; }));
  // Valve and losses.
  ParameterSpec valve =
      field("device.valve_area", "m^2", "valve flow area A_v (0 = sealed gas spring)", {0.0, 0.1},
            "0 (sealed) to 0.1 m^2", {1e-8, 1e-3}, kAreaUnits,
            [](Config& c) -> double& { return c.device.valve_area; });
  valve.zero_plausible = true;
  r->push_back(valve);
  r->push_back(field("device.discharge_coefficient", "-", "valve discharge coefficient C_d",
                     {0.0, 1.0, true, false}, "a fraction of the ideal flow", {0.2, 1.0}, {},
                     [](Config& c) -> double& { return c.device.discharge_coefficient; }));
  r->push_back(field("device.friction", "N", "Coulomb seal friction f_f", {0.0, 1e6}, "0 to 1 MN",
                     {0.0, 1e4}, {}, [](Config& c) -> double& { return c.device.friction; }));
  r->push_back(field("device.heat_transfer_coefficient", "W/(m^2 K)",
                     "gas-wall heat transfer coefficient alpha", {0.0, 1e5}, "0 to 1e5 W/(m^2 K)",
                     {0.0, 2000.0}, {},
                     [](Config& c) -> double& { return c.device.heat_transfer_coefficient; }));
}

void add_gas_and_ambient(std::vector<ParameterSpec>* r) {
  // Gas (assumed physical: any real gas, R = 8314 / molar mass from hydrogen down to 350 g/mol).
  r->push_back(field("gas.R", "J/(kg K)", "specific gas constant", {20.0, 5000.0},
                     "a real gas has 20 to 5000 J/(kg K) (hydrogen: 4124)", {100.0, 4200.0},
                     kSpecificHeatUnits, [](Config& c) -> double& { return c.device.gas.R; }));
  r->push_back(field("gas.cv", "J/(kg K)", "specific heat at constant volume", {50.0, 50000.0},
                     "a real gas has 50 to 50000 J/(kg K)", {300.0, 15000.0}, kSpecificHeatUnits,
                     [](Config& c) -> double& { return c.device.gas.cv; }));
  r->push_back(field("gas.cp", "J/(kg K)", "specific heat at constant pressure", {50.0, 50000.0},
                     "a real gas has 50 to 50000 J/(kg K)", {300.0, 15000.0}, kSpecificHeatUnits,
                     [](Config& c) -> double& { return c.device.gas.cp; }));
  r->push_back(field("gas.kappa", "-", "isentropic exponent of the valve law",
                     {1.0, 1.7, true, false}, "an ideal gas has 1 < kappa <= 5/3", {1.05, 1.67}, {},
                     [](Config& c) -> double& { return c.device.gas.kappa; }));
  // Ambient.
  r->push_back(field("ambient.pressure", "Pa", "ambient pressure (absolute)", {1e3, 1e7},
                     "an absolute pressure: 1 kPa to 10 MPa", {5e4, 1.2e5}, kPressureUnits,
                     [](Config& c) -> double& { return c.device.ambient.pressure; }));
  r->push_back(field("ambient.temperature", "K", "ambient (wall) temperature", {100.0, 1000.0},
                     "in kelvin: 100 K to 1000 K", {230.0, 330.0}, kTemperatureUnits,
                     [](Config& c) -> double& { return c.device.ambient.temperature; }));
}

void add_initial(std::vector<ParameterSpec>* r) {
  // Initial state (absolute pressures, kelvin).
  const ValueRange p_phys{1e3, 1e8}, p_plaus{5e4, 2e7}, t_phys{100.0, 1000.0},
      t_plaus{200.0, 400.0};
  const char* p_reason =
      "an absolute pressure: below 1 kPa is near vacuum, above 100 MPa no gas spring holds";
  const char* t_reason = "in kelvin: 100 K to 1000 K";
  ParameterSpec both_p = custom(
      field("initial.pressure", "Pa", "initial pressure of both chambers", p_phys, p_reason,
            p_plaus, kPressureUnits, nullptr),
      [](const Config& c) { return c.initial.pressure_C; },
      [](Config* c, double v) { c->initial.pressure_C = c->initial.pressure_D = v; });
  both_p.alias = true;
  r->push_back(both_p);
  r->push_back(field("initial.pressure_C", "Pa", "initial pressure of chamber C", p_phys, p_reason,
                     p_plaus, kPressureUnits,
                     [](Config& c) -> double& { return c.initial.pressure_C; }));
  r->push_back(field("initial.pressure_D", "Pa", "initial pressure of chamber D", p_phys, p_reason,
                     p_plaus, kPressureUnits,
                     [](Config& c) -> double& { return c.initial.pressure_D; }));
  ParameterSpec both_t = custom(
      field("initial.temperature", "K", "initial temperature of both chambers", t_phys, t_reason,
            t_plaus, kTemperatureUnits, nullptr),
      [](const Config& c) { return c.initial.temperature_C; },
      [](Config* c, double v) { c->initial.temperature_C = c->initial.temperature_D = v; });
  both_t.alias = true;
  r->push_back(both_t);
  r->push_back(field("initial.temperature_C", "K", "initial temperature of chamber C", t_phys,
                     t_reason, t_plaus, kTemperatureUnits,
                     [](Config& c) -> double& { return c.initial.temperature_C; }));
  r->push_back(field("initial.temperature_D", "K", "initial temperature of chamber D", t_phys,
                     t_reason, t_plaus, kTemperatureUnits,
                     [](Config& c) -> double& { return c.initial.temperature_D; }));
}

void add_controller(std::vector<ParameterSpec>* r) {
  // Controller (MODEL.md 5). The relay's threshold and hysteresis have no physical upper
  // bound: a recording of a device whose valve never opens (valve_area = 0, or a threshold
  // no force reaches, e.g. force_ref = 1e9 N in the MBARI set) is valid; any finite value
  // >= 0 is accepted, a large one only warned about (and not even that without a valve).
  constexpr double kNoBound = std::numeric_limits<double>::infinity();
  const size_t first = r->size();
  r->push_back(field("controller.force_ref", "N", "relay threshold F_ref", {0.0, kNoBound},
                     "a threshold force is not negative", {0.0, 1e5}, {},
                     [](Config& c) -> double& { return c.controller.force_ref; }));
  r->push_back(field("controller.hysteresis", "N", "relay hysteresis dF", {0.0, kNoBound},
                     "a hysteresis is not negative", {0.0, 1e4}, {},
                     [](Config& c) -> double& { return c.controller.hysteresis; }));
  r->push_back(field("controller.sample_period", "s",
                     "controller sample period T_s (0 = ideal relay)", {0.0, 10.0}, "0 to 10 s",
                     {0.0, 0.1}, kTimeUnits,
                     [](Config& c) -> double& { return c.controller.sample_period; }));
  r->push_back(field("controller.delay", "s", "valve dead time tau", {0.0, 10.0}, "0 to 10 s",
                     {0.0, 0.1}, kTimeUnits,
                     [](Config& c) -> double& { return c.controller.delay; }));
  r->push_back(field("controller.min_dwell", "s",
                     "least time between two relay commands (valve minimum dwell; 0 = none)",
                     {0.0, 10.0}, "0 to 10 s", {0.0, 0.1}, kTimeUnits,
                     [](Config& c) -> double& { return c.controller.min_dwell; }));
  // [controller.force_ref_schedule] ("speed" = F_ref, [m/s] = [N], linear, clamped) is a table,
  // not one number: config.h documents it; its speeds keep test.speed's range and its
  // thresholds controller.force_ref's.
  r->push_back(field("controller.speed_error", "-",
                     "relative error of the measured impact speed the schedule is read at",
                     {-0.9, 10.0}, "-90 % to +1000 %", {-0.2, 0.2}, {},
                     [](Config& c) -> double& { return c.controller.speed_error; }));
  for (size_t i = first; i < r->size(); ++i) (*r)[i].valve_only = true;
}

// The [test] drive's keys: each exists for some drives only.
ParameterSpec drive_key(ParameterSpec p, std::vector<DriveKind> drives,
                        double (*getter)(const Config&), void (*setter)(Config*, double)) {
  p = custom(std::move(p), getter, setter);
  p.drives = std::move(drives);
  return p;
}

void add_test(std::vector<ParameterSpec>* r) {
  r->push_back(drive_key(
      field("test.amplitude", "m", "drive amplitude", {1e-6, 5.0}, "1 um to 5 m", {1e-4, 0.5},
            kLengthUnits, nullptr),
      {K::kSine, K::kTriangle},
      [](const Config& c) {
        if (c.drive.kind == K::kSine) return c.drive.sine.amplitude;
        if (c.drive.kind != K::kTriangle) no_such_key("test.amplitude", "\"sine\" or \"triangle\"");
        return c.drive.triangle.amplitude;
      },
      [](Config* c, double v) {
        if (c->drive.kind == K::kSine)
          c->drive.sine.amplitude = v;
        else if (c->drive.kind == K::kTriangle)
          c->drive.triangle.amplitude = v;
        else
          no_such_key("test.amplitude", "\"sine\" or \"triangle\"");
      }));
  r->push_back(drive_key(
      field("test.frequency", "Hz", "sine frequency", {1e-4, 1e3}, "1e-4 Hz to 1 kHz",
            {1e-2, 100.0}, {}, nullptr),
      {K::kSine},
      [](const Config& c) {
        if (c.drive.kind != K::kSine) no_such_key("test.frequency", "\"sine\"");
        return c.drive.sine.frequency;
      },
      [](Config* c, double v) {
        if (c->drive.kind != K::kSine) no_such_key("test.frequency", "\"sine\"");
        c->drive.sine.frequency = v;
      }));
  r->push_back(drive_key(
      field("test.speed", "m/s", "triangle speed or impact speed v0", {1e-3, 500.0},
            "1 mm/s to 500 m/s", {1e-2, 50.0}, {{"mm/s", 1e-3}, {"km/h", 1.0 / 3.6}}, nullptr),
      {K::kTriangle, K::kImpact},
      [](const Config& c) {
        if (c.drive.kind == K::kImpact) return c.drive.impact.speed;
        if (c.drive.kind != K::kTriangle) no_such_key("test.speed", "\"impact\" or \"triangle\"");
        return c.drive.triangle.speed;
      },
      [](Config* c, double v) {
        if (c->drive.kind == K::kImpact)
          c->drive.impact.speed = v;
        else if (c->drive.kind == K::kTriangle)
          c->drive.triangle.speed = v;
        else
          no_such_key("test.speed", "\"impact\" or \"triangle\"");
      }));
  r->push_back(drive_key(
      field("test.mass", "kg", "impacting mass M", {1e-3, 1e5}, "1 g to 100 t", {0.05, 1e4},
            {{"g", 1e-3}}, nullptr),
      {K::kImpact},
      [](const Config& c) {
        if (c.drive.kind != K::kImpact) no_such_key("test.mass", "\"impact\"");
        return c.drive.impact.mass;
      },
      [](Config* c, double v) {
        if (c->drive.kind != K::kImpact) no_such_key("test.mass", "\"impact\"");
        c->drive.impact.mass = v;
      }));
  r->push_back(drive_key(
      field("test.max_time", "s", "time limit of an impact", {0.0, 1e4, true, false},
            "up to 10000 s", {1e-3, 100.0}, kTimeUnits, nullptr),
      {K::kImpact},
      [](const Config& c) {
        if (c.drive.kind != K::kImpact) no_such_key("test.max_time", "\"impact\"");
        return c.drive.impact.max_time;
      },
      [](Config* c, double v) {
        if (c->drive.kind != K::kImpact) no_such_key("test.max_time", "\"impact\"");
        c->drive.impact.max_time = v;
      }));
  ParameterSpec cycles = drive_key(
      field("test.cycles", "-", "drive cycles (an integer)", {1.0, 100000.0},
            "an integer in [1, 100000]", {1.0, 100000.0}, {}, nullptr),
      {K::kSine, K::kTriangle},
      [](const Config& c) {
        if (c.drive.kind == K::kSine) return static_cast<double>(c.drive.sine.cycles);
        if (c.drive.kind != K::kTriangle) no_such_key("test.cycles", "\"sine\" or \"triangle\"");
        return static_cast<double>(c.drive.triangle.cycles);
      },
      nullptr);
  cycles.study = false;
  r->push_back(cycles);
}

// The effect parameters of core/effects.h, as [effects.<id>] keys.
void add_effects(std::vector<ParameterSpec>* r) {
  for (int i = 0; i < kEffectParameterCount; ++i) {
    const EffectParameterSpec& e = kEffectParameters[i];
    const std::string unit = e.unit;
    const std::vector<UnitMistake> mistakes = unit == "s"     ? kTimeUnits
                                              : unit == "m^2" ? kAreaUnits
                                              : unit == "m^3" ? kVolumeUnits
                                                              : std::vector<UnitMistake>{};
    ParameterSpec p = field("", e.unit, "", e.physical, "", e.plausible, mistakes, nullptr);
    p.key = fmt::format("effects.{}.{}", e.effect, e.name);
    p.meaning = fmt::format("{} of the {} effect", e.name, e.effect);
    p.physical_reason = fmt::format("{} {} to {} {}", e.name, short_num(e.physical.min),
                                    short_num(e.physical.max), e.unit);
    p.effect_parameter = i;
    r->push_back(p);
  }
}

std::vector<ParameterSpec> make_registry() {
  std::vector<ParameterSpec> r;
  add_geometry_and_losses(&r);
  add_gas_and_ambient(&r);
  add_initial(&r);
  add_controller(&r);
  add_test(&r);
  add_effects(&r);
  return r;
}

}  // namespace

std::string PhysicsIssue::text() const {
  return fmt::format("{} = {}: {}", key_where(key), num(value), rule);
}

bool ValueRange::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

double ParameterSpec::get(const Config& config) const {
  if (effect_parameter >= 0) return config.effects[effect_parameter];
  if (getter) return getter(config);
  PAA_CHECK(ref != nullptr, "a registry entry without an accessor");
  return ref(const_cast<Config&>(config));  // only read
}

void ParameterSpec::set(Config* config, double value) const {
  if (effect_parameter >= 0) {
    config->effects.set(effect_parameter, value);
  } else if (setter) {
    setter(config, value);
  } else if (ref) {
    ref(*config) = value;
  } else {
    throw InputError(fmt::format("parameter {} cannot be set (a count of the drive)", key));
  }
}

std::string ParameterSpec::table() const { return key.substr(0, key.rfind('.')); }
std::string ParameterSpec::name() const { return key.substr(key.rfind('.') + 1); }
std::string ParameterSpec::where() const { return key_where(key); }

bool ParameterSpec::applies_to(const Config& config) const {
  if (drives.empty()) return true;
  for (DriveKind k : drives)
    if (k == config.drive.kind) return true;
  return false;
}

const std::vector<ParameterSpec>& parameter_registry() {
  static const std::vector<ParameterSpec> registry = make_registry();
  return registry;
}

const ParameterSpec* find_parameter(std::string_view key) {
  for (const ParameterSpec& p : parameter_registry())
    if (key == p.key) return &p;
  return nullptr;
}

std::string probable_unit(const ParameterSpec& spec, double value) {
  std::string hint;
  for (const UnitMistake& m : spec.mistakes) {
    const double si = m.factor * value + m.offset;
    if (!spec.plausible.contains(si)) continue;
    hint += fmt::format("{}{} ({} {} = {} {})", hint.empty() ? "" : " or ", m.unit,
                        short_num(value), m.unit, short_num(si), spec.unit);
  }
  return hint.empty() ? "" : "; was it given in " + hint + "?";
}

std::string physical_rule(const ParameterSpec& spec, double value) {
  if (std::isnan(value)) return "must be a finite number";
  // An infinity inside an unbounded range (controller.force_ref = inf) is not a number either.
  if (std::isinf(value) &&
      (value > 0 ? std::isinf(spec.physical.max) : std::isinf(spec.physical.min)))
    return "must be a finite number";
  const ValueRange& r = spec.physical;
  if (r.contains(value)) return "";
  std::string rule;
  const bool low = r.min_open ? !(value > r.min) : !(value >= r.min);
  if (low) {
    rule = fmt::format("must be {} {}", r.min_open ? ">" : ">=", with_unit(r.min, spec.unit));
  } else {
    rule = fmt::format("must be {} {}", r.max_open ? "<" : "<=", with_unit(r.max, spec.unit));
  }
  return rule + " (" + spec.physical_reason + ")" + probable_unit(spec, value);
}

std::string plausibility_warning(const ParameterSpec& spec, double value, const Device* device) {
  if (spec.valve_only && device != nullptr && device->valve_area == 0.0) return "";
  if (!spec.physical.contains(value) || spec.plausible.contains(value)) return "";
  if (spec.zero_plausible && value == 0.0) return "";
  const std::string hint = probable_unit(spec, value);
  return fmt::format("outside the plausible range [{}, {}] {} of a {}{}",
                     short_num(spec.plausible.min), short_num(spec.plausible.max), spec.unit,
                     spec.meaning, hint.empty() ? " (possible, but check it)" : hint);
}

void check_cross_rules(const Config& c, PhysicsCheck* out) {
  const Geometry& g = c.device.geometry;
  auto error = [&](const char* key, double v, const std::string& rule) {
    out->errors.push_back({key, v, rule});
  };
  auto warn = [&](const char* key, double v, const std::string& why) {
    out->warnings.push_back({key, v, why});
  };
  if (!(g.rod_area < g.piston_area)) {
    error("device.rod_area", g.rod_area,
          fmt::format("must be < piston_area = {}", num(g.piston_area)));
  }
  // eq (8): V_C(s) = V_C0 - A1 s must stay positive over the whole stroke.
  if (!(g.volume_C0 - g.piston_area * g.stroke > 0)) {
    error("device.stroke", g.stroke,
          fmt::format("piston_area * stroke = {} >= volume_C0 = {}: the stroke empties chamber C",
                      num(g.piston_area * g.stroke), num(g.volume_C0)));
  }
  // Cross-table rule (MODEL.md 5): an ideal relay with dF = 0 chatters.
  if (c.controller.sample_period == 0 && c.device.valve_area > 0 &&
      !(c.controller.hysteresis > 0)) {
    error("controller.hysteresis", c.controller.hysteresis,
          "must be > 0 when sample_period = 0 and [device] valve_area > 0 (an ideal relay with "
          "zero hysteresis switches infinitely often)");
  }
  const double amplitude = c.drive.kind == DriveKind::kSine       ? c.drive.sine.amplitude
                           : c.drive.kind == DriveKind::kTriangle ? c.drive.triangle.amplitude
                                                                  : 0.0;
  if (2 * amplitude > g.stroke) {
    error("test.amplitude", amplitude,
          fmt::format("2 * amplitude = {} must be <= [device] stroke = {}", num(2 * amplitude),
                      num(g.stroke)));
  }
  // Warnings: possible, but an engineer would want to hear about them.
  if (c.device.valve_area > g.piston_area) {
    warn("device.valve_area", c.device.valve_area,
         fmt::format("larger than the piston area {} m^2 (a valve in the piston cannot be; was "
                     "it given in mm^2?)",
                     num(g.piston_area)));
  }
  const double pa = c.device.ambient.pressure;
  if (c.initial.pressure_C < pa || c.initial.pressure_D < pa) {
    warn("initial.pressure", std::min(c.initial.pressure_C, c.initial.pressure_D),
         fmt::format("below the ambient pressure {} Pa (pressures are absolute: was a gauge "
                     "pressure given?)",
                     num(pa)));
  }
  const Gas& gas = c.device.gas;
  if (std::abs(gas.cp - gas.cv - gas.R) > 0.05 * gas.R) {
    warn("gas.R", gas.R,
         fmt::format("differs from cp - cv = {} by more than 5 % (an ideal gas has R = cp - cv)",
                     num(gas.cp - gas.cv)));
  }
  const double area_from_bore = std::numbers::pi * g.bore * g.bore / 4.0;
  if (std::abs(g.piston_area - area_from_bore) > 0.1 * area_from_bore) {
    warn("device.piston_area", g.piston_area,
         fmt::format("differs by more than 10 % from pi bore^2 / 4 = {} m^2", num(area_from_bore)));
  }
  // stribeck_friction is breakaway friction above the Coulomb level (RECORDINGS.md): with
  // F_s < f_f its law dips below f_f at low speed instead. Simulated as given (a warning, as
  // for an implausible value), since the law is defined there too.
  constexpr int kBreakaway = effect_parameter("stribeck_friction.breakaway_force");
  if (c.effects.active(find_effect("stribeck_friction")) &&
      c.effects[kBreakaway] < c.device.friction) {
    warn("effects.stribeck_friction.breakaway_force", c.effects[kBreakaway],
         fmt::format("below [device] friction = {} N: the law then dips below the Coulomb level "
                     "at low speed, which is not breakaway friction (RECORDINGS.md: F_s >= f_f)",
                     num(c.device.friction)));
  }
}

PhysicsCheck check_physics(const Config& config) {
  PhysicsCheck out;
  for (const ParameterSpec& p : parameter_registry()) {
    if (p.alias || !p.applies_to(config)) continue;
    const double v = p.get(config);
    if (std::string rule = physical_rule(p, v); !rule.empty()) {
      out.errors.push_back({p.key, v, rule});
    } else if (std::string why = plausibility_warning(p, v, &config.device); !why.empty()) {
      out.warnings.push_back({p.key, v, why});
    }
  }
  check_cross_rules(config, &out);
  return out;
}

std::string check_config(const Config& c) {
  const PhysicsCheck check = check_physics(c);
  if (!check.errors.empty()) return check.errors.front().text();
  if (std::string broken = validate(c.device); !broken.empty()) return broken;
  return "";
}

const std::vector<std::string>& study_parameter_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const ParameterSpec& p : parameter_registry())
      if (p.study) k.push_back(p.key);
    return k;
  }();
  return keys;
}

const ParameterSpec& study_parameter(std::string_view key) {
  const ParameterSpec* spec = find_parameter(key);
  if (spec == nullptr || !spec->study) {
    std::string known;
    for (const std::string& k : study_parameter_keys()) known += (known.empty() ? "" : ", ") + k;
    throw InputError("unknown parameter \"" + std::string(key) + "\" (known: " + known + ")");
  }
  return *spec;
}

void set_parameter(Config* c, std::string_view key, double value) {
  study_parameter(key).set(c, value);
}

double get_parameter(const Config& config, std::string_view key) {
  return study_parameter(key).get(config);
}

std::string parameter_unit(std::string_view key) {
  const ParameterSpec* spec = find_parameter(key);
  return spec == nullptr ? "SI" : spec->unit;
}

std::string check_parameter_value(std::string_view key, double value,
                                  std::vector<std::string>* warnings) {
  const ParameterSpec& spec = study_parameter(key);
  if (std::string rule = physical_rule(spec, value); !rule.empty()) return rule;
  if (warnings != nullptr) {
    if (std::string why = plausibility_warning(spec, value); !why.empty()) {
      warnings->push_back(fmt::format("{} = {}: {}", key, format_number(value), why));
    }
  }
  return "";
}

}  // namespace paa
