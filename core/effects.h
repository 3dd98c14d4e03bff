// effects.h: the registry of the effects the baseline model leaves out (RECORDINGS.md effect
// ids), and the one flat container of their parameter values.
//
// Each effect is one entry of kEffects and its parameters entries of kEffectParameters (in the
// same order, an effect's parameters side by side): the RECORDINGS.md id and parameter names
// with their SI units, whether it belongs to the device (shared by every recording of a set) or
// to the acquisition (the measurement chain of one recording: channel_delay,
// temperature_sensor_lag), where its physics acts (its hook), the words of the verdict, the
// ranges of a config value (physical: an error outside; plausible: a warning), what the
// diagnosis fits (bounds and a typical size relative to the device, starting sizes) and the
// value the proof conceals. The values of all parameters live in EffectValues, indexed by
// effect_parameter("id.name"), a compile-time lookup in the table (a misspelt key does not
// build). A config file carries them in [effects.<id>] tables (core/config.h).
//
// Adding an effect: one entry in kEffects, its parameters in kEffectParameters, and its
// physics term where its hook says (core/model.cpp for the right-hand side,
// core/measurement.cpp for the measurement chain); the config reader, the study parameters, the
// diagnosis and the proof take it from here (ARCHITECTURE.md).
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "core/quantity.h"
#include "core/value_range.h"

namespace paa {

// Whom an effect belongs to (RECORDINGS.md, last paragraph of the effect table).
enum class EffectDomain {
  kDevice,       // the device: one value for every recording of a set
  kAcquisition,  // the measurement chain of a recording: may differ from recording to recording
};
constexpr NameTable<EffectDomain, 2> kEffectDomainNames{{{
    {EffectDomain::kDevice, "device"},
    {EffectDomain::kAcquisition, "acquisition"},
}}};

// Where an effect's physics term acts.
enum class EffectHook {
  kRightHandSide,  // a term of Model::rhs (core/model.cpp)
  kGeometry,       // the chamber volumes (core/device.cpp chamber_geometry)
  kController,     // the valve's dead time (core/simulate.cpp)
  kFirstOrderLag,  // the sensors of the parameter's group read through a first-order lag
  kTimeShift,      // the channels of the parameter's group read the signal late
};

// A size of the diagnosis's fit relative to the recording set: min(cap, factor * reference).
enum class SizeReference {
  kAbsolute,   // factor itself, in the parameter's unit
  kValveArea,  // [m^2] max(A_v, 1e-6) of the nominal device
  kVolumeC0,   // [m^3] V_C0 of the nominal device
  kVolumeD0,   // [m^3] V_D0 of the nominal device
  kDuration,   // [s] the shortest recording
  kFriction,   // [N] f_f of the nominal device
};
struct FitSize {
  double factor = 0.0;
  SizeReference reference = SizeReference::kAbsolute;
  double cap = 1e300;  // in the parameter's unit
};

constexpr int kMaxEffectStarts = 4;

struct EffectParameterSpec {
  const char* effect;           // the effect id
  const char* name;             // RECORDINGS.md parameter name
  const char* unit;             // SI unit
  ValueRange physical;          // a config value outside: an error
  ValueRange plausible;         // a config value outside (but physical): a warning
  ChannelGroup group;           // the channels it acts on (kAll: not a channel's parameter)
  FitSize lower, upper, scale;  // the diagnosis's bounds and typical size
  std::array<FitSize, kMaxEffectStarts> starts;  // its starting sizes (EffectSpec::starts)
  double proof;  // the value the proof conceals (0: this parameter stays off there)
  // The effect's term is off while this parameter is 0, whatever its others are (the Model's
  // switch: stribeck_friction needs both F_s and v_st, wall_heating its heat capacity).
  bool needed = false;
  // The registry key (core/parameters.h) of a nominal parameter whose value the diagnosis fits
  // this one above, or nullptr: its fit variable is then the excess (value - that key's value
  // at the same model point, >= lower), and lower, upper, scale and starts are sizes of the
  // excess; the config, the model and every report keep the parameter itself.
  const char* fitted_over = nullptr;
};

struct EffectSpec {
  const char* id;  // RECORDINGS.md effect id
  EffectDomain domain;
  EffectHook hook;
  const char* phrase;   // the verdict's words ("gas leaks past the piston seal between C and D")
  const char* physics;  // what the term is and where it is written
  // Diagnosis: stage 0 is tried first (timing before gas physics, RECORDINGS.md), stage 1 by
  // forward selection in registry order.
  int stage;
  bool needs_valve;            // applies only to a device with a valve
  bool start_from_delay_scan;  // starts from a scan of its delays instead of `starts`
  int starts;                  // the starting sizes of its parameters that are used
  const char* proof_note;      // the proof's description of the concealed size
  // What the data may not tell apart from it (issue 11 item 3): space-separated effect ids and
  // parameter keys (core/parameters.h) whose fit can mimic it on some test programs, and the
  // test that would separate them (the report's hint when the diagnosis finds them confounded).
  const char* rivals;
  const char* separating_test;
  // Why the diagnosis does not try it unless asked (DiagnosisOptions::candidates names it), or
  // nullptr: it is in the default vocabulary. An effect whose proof set is not diagnosed, or that
  // names itself falsely on the false-discovery sets, is withheld until it is.
  const char* withheld = nullptr;
  // A known limit of its identification that the proof states with the run's figure, or
  // nullptr: a sentence for results/diagnosis/proof.md with one {} where the proof's set of this
  // effect puts the relative error of each fitted parameter ("comes out 8.9 % low in this run"),
  // followed by the Coulomb friction's when `proof_limit_friction` (the two share a force).
  const char* proof_limit = nullptr;
  bool proof_limit_friction = false;
};

// Assumed physical ranges (an error outside: no absorber of this kind has the value) and
// plausible ones (a warning outside) of the effect parameters in a config file; the
// diagnosis's own fit bounds (lower, upper) are tighter and relative to the device.
inline constexpr EffectSpec kEffects[] = {
    {"seal_leakage", EffectDomain::kDevice, EffectHook::kRightHandSide,
     "gas leaks past the piston seal between C and D",
     "core/model.cpp rhs: an orifice (MODEL.md 3, C_d = 1) between C and D beside the valve", 1,
     false, false, 3, "8e-8 m^2 (a 0.32 mm hole; 4 % of the open valve's C_d A_v)", "",
     "a test with the valve held closed and a pressure difference across the piston (only the seal "
     "lets gas pass then)"},
    {"rod_leakage", EffectDomain::kDevice, EffectHook::kRightHandSide,
     "gas escapes from D to ambient past the rod seal",
     "core/model.cpp rhs: an orifice (C_d = 1) between D and ambient (gas that leaks in is at T_a)",
     1, false, false, 3, "5e-9 m^2 (a 0.08 mm hole)", "",
     "a long dwell at a chamber pressure well above ambient (only the rod seal loses gas to "
     "ambient)"},
    {"valve_delay", EffectDomain::kDevice, EffectHook::kController,
     "the valve follows its command late",
     "core/simulate.cpp: added to the controller's dead time tau", 1, true, false, 3,
     "3 ms dead time of the valve after its command", "",
     "a recording of the valve position itself (the valve, not the channels, is late)"},
    {"viscous_friction", EffectDomain::kDevice, EffectHook::kRightHandSide,
     "there is friction proportional to speed",
     "core/model.cpp friction_force: c zdot beside the Coulomb law", 1, false, false, 3,
     "200 N s/m (50 N at 0.25 m/s)", "device.friction",
     "a second speed (Coulomb friction is the same at every speed, viscous friction grows with "
     "it)",
     nullptr,
     "its model-form bias is larger than its formal uncertainty: {}, because the smoothed "
     "Coulomb law and the viscous term share the low-speed force",
     true},
    {"dead_volume", EffectDomain::kDevice, EffectHook::kGeometry,
     "the chambers hold unswept dead volume",
     "core/device.cpp chamber_geometry: added to V_C0 and V_D0 (the wetted areas follow)", 1, false,
     false, 4, "10 cm^3 on C (11 % of V_C0), 3 cm^3 on D (26 % of V_D0)",
     "initial.pressure_C initial.pressure_D",
     "a second stroke amplitude or initial pressure measured independently (a wrong initial "
     "pressure scales the polytrope, a dead volume flattens it at large strokes)"},
    {"temperature_sensor_lag", EffectDomain::kAcquisition, EffectHook::kFirstOrderLag,
     "the temperature sensors lag the gas",
     "core/measurement.cpp: the temperature channels read T_m with tau dT_m/dt = T - T_m", 1, false,
     false, 3, "50 ms time constant of both temperature sensors", "channel_delay",
     "a fast temperature change, e.g. a step of the displacement (a delay shifts the signal whole, "
     "a lag rounds it)"},
    {"piston_inertia", EffectDomain::kDevice, EffectHook::kRightHandSide,
     "the moving mass adds m z'' to the force",
     "core/model.cpp: (M + m) zddot in an impact, F_e + m zddot in the reaction force", 1, false,
     false, 3, "1.5 kg moving mass (30 N at the 20 m/s^2 blends)", "viscous_friction",
     "a second acceleration at the same speed (the inertia force follows z'', friction follows "
     "z')",
     nullptr,
     "it is fitted with m times the acceleration of a local quadratic through the 11 recorded z "
     "rows around each force sample (the drive's spline follows the z noise: its z'' is as noisy "
     "as the signal), which smooths the 20 m/s^2 blends: {}. Its leave-one-out check accepts a "
     "held-out test that gets at most 5 % (or the significance) worse, as the sine test does "
     "there"},
    {"channel_delay", EffectDomain::kAcquisition, EffectHook::kTimeShift,
     "recorded channels lag the displacement",
     "core/measurement.cpp: a channel at t reads the signal at t - delay", 0, false, true, 0,
     "pressure channels 10 ms late (F and T on time)", "temperature_sensor_lag valve_delay",
     "a fast change of the signal, e.g. a step of the displacement (a delay shifts it whole, a lag "
     "rounds it, a late valve changes only what follows a switch)"},
    {"convective_heat_transfer", EffectDomain::kDevice, EffectHook::kRightHandSide,
     "wall heat transfer grows with the gas motion",
     "core/model.cpp rhs: alpha -> alpha + k abs(zdot) in eq (12)", 1, false, false, 3,
     "k = 100 W/(m^2 K) per m/s (alpha 25 -> 50 at 0.25 m/s)", "device.heat_transfer_coefficient",
     "a second speed (only the convective term makes the wall heat transfer grow with speed)"},
    {"stribeck_friction", EffectDomain::kDevice, EffectHook::kRightHandSide,
     "the seal friction breaks away above its Coulomb level at low speed",
     "core/model.cpp friction_level: f_f + (F_s - f_f) exp(-(zdot/v_st)^2) in the Coulomb law "
     "(and the impact's stick, core/simulate.cpp)",
     1, false, false, 4, "breakaway force 45 N (3 f_f) with a Stribeck speed of 0.03 m/s",
     "device.friction viscous_friction",
     "a slow and a fast stroke (the Stribeck excess acts only below v_st, Coulomb friction is the "
     "same at every speed, viscous friction grows with it)",
     "its proof set is not diagnosed: the drive's speed (a spline through the recorded z) is "
     "noise at standstill, which the breakaway law turns into force the recordings do not show "
     "(on that set the truth itself fits the recorded z worse than Coulomb friction alone). "
     "Three remedies were tried and not kept (figures in the notes of the stops that tried "
     "them). A friction speed with that noise shrunk by its significance makes the effect's "
     "fit significant, but a held-out triangle vetoes it (the remaining speed noise on the "
     "dwells still becomes breakaway force). A smoothing spline of the whole drive rounds the "
     "tests' starts and blends and breaks most of the other proof sets. A friction speed from "
     "windows that grow where the motion is smooth (local quadratics with the intersection of "
     "confidence intervals rule) diagnoses this set and every other proof set when the stand "
     "smooths its Coulomb friction as the diagnosis assumes (f tanh(zdot / 0.02 m/s)); but with "
     "the speed's noise gone, a stand that smooths it otherwise (the false-discovery study's "
     "nuisance) is read as breakaway friction or viscous friction, false names; and fitting "
     "that smoothing speed as a stand property trades it against the breakaway force (the data "
     "fix F_s / v_s, the law's slope at rest: F_s then misses by more than 25 %) and still "
     "leaves false names. Telling them apart needs tests that dwell at 5 to 50 mm/s (a slow "
     "sine, steady passes at several low speeds)"},
    {"wall_heating", EffectDomain::kDevice, EffectHook::kRightHandSide,
     "the cylinder walls warm up with the gas",
     "core/model.cpp rhs: each chamber's gas exchanges heat with its wall temperature T_w (two "
     "more states, C_w dT_w/dt = alpha A (T - T_w) - G (T_w - T_a)) instead of T_a",
     1, false, false, 3,
     "0.5 J/K per chamber wall (a thin inner wall layer), no conductance "
     "to ambient",
     "device.heat_transfer_coefficient convective_heat_transfer",
     "a long dwell after a compression (the gas cools to a wall that is itself still warm, and the "
     "wall only slowly to ambient: a lower alpha slows the first part, not the second)"},
};

namespace effect_sizes {
using R = SizeReference;
constexpr FitSize abs(double v) { return {v, R::kAbsolute}; }
constexpr FitSize of(double f, R reference, double cap = 1e300) { return {f, reference, cap}; }
constexpr FitSize kZero{};
}  // namespace effect_sizes

inline constexpr EffectParameterSpec kEffectParameters[] = {
    // id, name, unit, physical, plausible, group, lower, upper, scale, starts, proof
    {"seal_leakage",
     "leak_area",
     "m^2",
     {0.0, 0.1},
     {0.0, 1e-5},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::of(0.5, SizeReference::kValveArea),
     effect_sizes::of(0.02, SizeReference::kValveArea),
     {effect_sizes::of(0.003, SizeReference::kValveArea),
      effect_sizes::of(0.02, SizeReference::kValveArea),
      effect_sizes::of(0.1, SizeReference::kValveArea)},
     8e-8},
    {"rod_leakage",
     "leak_area",
     "m^2",
     {0.0, 0.1},
     {0.0, 1e-5},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::of(0.05, SizeReference::kValveArea),
     effect_sizes::of(0.002, SizeReference::kValveArea),
     {effect_sizes::of(0.0005, SizeReference::kValveArea),
      effect_sizes::of(0.003, SizeReference::kValveArea),
      effect_sizes::of(0.015, SizeReference::kValveArea)},
     5e-9},
    {"valve_delay",
     "delay",
     "s",
     {0.0, 10.0},
     {0.0, 0.1},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::of(0.2, SizeReference::kDuration, 0.05),
     effect_sizes::abs(2e-3),
     {effect_sizes::abs(0.5e-3), effect_sizes::abs(2e-3), effect_sizes::abs(6e-3)},
     3e-3},
    {"viscous_friction",
     "damping",
     "N s/m",
     {0.0, 1e7},
     {0.0, 1e4},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::abs(5000.0),
     effect_sizes::abs(100.0),
     {effect_sizes::abs(30.0), effect_sizes::abs(150.0), effect_sizes::abs(600.0)},
     200.0},
    {"dead_volume",
     "volume_C",
     "m^3",
     {0.0, 1.0},
     {0.0, 0.05},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::of(1.0, SizeReference::kVolumeC0),
     effect_sizes::of(0.05, SizeReference::kVolumeC0),
     {effect_sizes::of(0.05, SizeReference::kVolumeC0), effect_sizes::kZero,
      effect_sizes::of(0.1, SizeReference::kVolumeC0),
      effect_sizes::of(0.02, SizeReference::kVolumeC0)},
     1e-5},
    {"dead_volume",
     "volume_D",
     "m^3",
     {0.0, 1.0},
     {0.0, 0.05},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::of(2.0, SizeReference::kVolumeD0),
     effect_sizes::of(0.1, SizeReference::kVolumeD0),
     {effect_sizes::kZero, effect_sizes::of(0.2, SizeReference::kVolumeD0),
      effect_sizes::of(0.2, SizeReference::kVolumeD0),
      effect_sizes::of(0.05, SizeReference::kVolumeD0)},
     3e-6},
    {"temperature_sensor_lag",
     "time_constant",
     "s",
     {0.0, 1000.0},
     {0.0, 5.0},
     ChannelGroup::kTemperature,
     effect_sizes::kZero,
     effect_sizes::of(1.0, SizeReference::kDuration, 2.0),
     effect_sizes::abs(0.05),
     {effect_sizes::abs(0.01), effect_sizes::abs(0.05), effect_sizes::abs(0.2)},
     0.05},
    {"piston_inertia",
     "mass",
     "kg",
     {0.0, 1e5},
     {0.0, 100.0},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::abs(50.0),
     effect_sizes::abs(1.0),
     {effect_sizes::abs(0.3), effect_sizes::abs(1.5), effect_sizes::abs(6.0)},
     1.5},
    {"channel_delay",
     "delay_p",
     "s",
     {0.0, 10.0},
     {0.0, 1.0},
     ChannelGroup::kPressure,
     effect_sizes::kZero,
     effect_sizes::of(0.25, SizeReference::kDuration, 0.5),
     effect_sizes::abs(2e-3),
     {},
     0.01},
    {"channel_delay",
     "delay_F",
     "s",
     {0.0, 10.0},
     {0.0, 1.0},
     ChannelGroup::kForce,
     effect_sizes::kZero,
     effect_sizes::of(0.25, SizeReference::kDuration, 0.5),
     effect_sizes::abs(2e-3),
     {},
     0.0},
    {"channel_delay",
     "delay_T",
     "s",
     {0.0, 10.0},
     {0.0, 1.0},
     ChannelGroup::kTemperature,
     effect_sizes::kZero,
     effect_sizes::of(0.25, SizeReference::kDuration, 0.5),
     effect_sizes::abs(2e-3),
     {},
     0.0},
    {"convective_heat_transfer",
     "speed_coefficient",
     "W/(m^2 K) per m/s",
     {0.0, 1e6},
     {0.0, 1e4},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::abs(5000.0),
     effect_sizes::abs(50.0),
     {effect_sizes::abs(20.0), effect_sizes::abs(100.0), effect_sizes::abs(400.0)},
     100.0},
    // stribeck_friction: F_s is the friction at rest, the whole breakaway force (RECORDINGS.md).
    // The effect is breakaway friction ABOVE the Coulomb level, F_s >= f_f: the diagnosis fits
    // the excess F_s - f_f >= 0 over the friction of the same model point (fitted jointly), so
    // that a dip below f_f at low speed (what smoothed Coulomb friction looks like) is outside
    // the effect. Its starts scan v_st log-spaced at an excess of one f_f of the nominal device
    // (F_s = 2 f_f) and one of three f_f (F_s = 4 f_f): relative to the device's friction, of
    // which a breakaway excess is a multiple on any stand (the excess starts the absolute
    // 30/60 N F_s starts stood for at the nominal 15 N). The cost is nearly linear in the
    // excess but not in v_st.
    {"stribeck_friction",
     "breakaway_force",
     "N",
     {0.0, 1e6},
     {0.0, 1e4},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::abs(2000.0),
     effect_sizes::abs(20.0),
     {effect_sizes::of(1.0, SizeReference::kFriction),
      effect_sizes::of(1.0, SizeReference::kFriction),
      effect_sizes::of(1.0, SizeReference::kFriction),
      effect_sizes::of(3.0, SizeReference::kFriction)},
     45.0,
     true,
     "device.friction"},
    {"stribeck_friction",
     "stribeck_speed",
     "m/s",
     {0.0, 100.0},
     {0.0, 1.0},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::abs(1.0),
     effect_sizes::abs(0.02),
     {effect_sizes::abs(0.005), effect_sizes::abs(0.02), effect_sizes::abs(0.08),
      effect_sizes::abs(0.02)},
     0.03,
     true},
    // wall_heating: the heat capacity of each chamber's wall that exchanges heat with the gas on
    // the time scale of a test (a thin inner layer: a whole steel tube of ~100 J/K would not warm
    // measurably in seconds). The fit stays above 1e-3 J/K (0 is off: walls held at T_a).
    {"wall_heating",
     "heat_capacity",
     "J/K",
     {0.0, 1e9},
     {0.0, 1e5},
     ChannelGroup::kAll,
     effect_sizes::abs(1e-3),
     effect_sizes::abs(1e3),
     effect_sizes::abs(0.5),
     {effect_sizes::abs(0.1), effect_sizes::abs(0.5), effect_sizes::abs(3.0)},
     0.5,
     true},
    {"wall_heating",
     "conductance",
     "W/K",
     {0.0, 1e6},
     {0.0, 1e3},
     ChannelGroup::kAll,
     effect_sizes::kZero,
     effect_sizes::abs(10.0),
     effect_sizes::abs(0.1),
     {effect_sizes::abs(0.01), effect_sizes::abs(0.1), effect_sizes::abs(0.5)},
     0.0},
};

inline constexpr int kEffectCount = static_cast<int>(std::size(kEffects));
inline constexpr int kEffectParameterCount = static_cast<int>(std::size(kEffectParameters));

// The index of an effect id in kEffects, -1 when there is none.
constexpr int find_effect(std::string_view id) {
  for (int e = 0; e < kEffectCount; ++e)
    if (id == kEffects[e].id) return e;
  return -1;
}

// The parameters of effect `e`: kEffectParameters[first, first + count).
struct ParameterSpan {
  int first = 0, count = 0;
};
constexpr ParameterSpan effect_parameters(int e) {
  ParameterSpan span{-1, 0};
  for (int i = 0; i < kEffectParameterCount; ++i) {
    if (std::string_view(kEffectParameters[i].effect) != kEffects[e].id) continue;
    if (span.first < 0) span.first = i;
    ++span.count;
  }
  return span;
}

// The flat index of "id.name", at compile time where it is used in a constant expression.
consteval int effect_parameter(std::string_view key) {
  const size_t dot = key.find('.');
  for (int i = 0; i < kEffectParameterCount; ++i) {
    if (key.substr(0, dot) == kEffectParameters[i].effect &&
        key.substr(dot + 1) == kEffectParameters[i].name)
      return i;
  }
  throw "effect_parameter: no such effect parameter in kEffectParameters";
}

// The same at run time (-1 when there is none).
int find_effect_parameter(std::string_view key);

// The values of every effect parameter, all 0 by default: the MODEL.md baseline.
class EffectValues {
 public:
  double operator[](int index) const { return values_[index]; }
  void set(int index, double value);  // a valid index (PAA_CHECK)
  // Effect `e` is on: one of its parameters is not 0 and none of its needed ones is
  // (EffectParameterSpec::needed), the rule the Model switches its terms by.
  bool active(int e) const;
  // One of effect `e`'s parameters is not 0 (what a config file gave, on or not).
  bool given(int e) const;
  bool any() const;
  friend bool operator==(const EffectValues&, const EffectValues&) = default;

 private:
  std::array<double, kEffectParameterCount> values_{};
};

// The value of a fit size on a set of the given references.
struct SizeReferences {
  double valve_area = 0, volume_C0 = 0, volume_D0 = 0, duration = 0, friction = 0;
};
double fit_size(const FitSize& size, const SizeReferences& references);

}  // namespace paa
