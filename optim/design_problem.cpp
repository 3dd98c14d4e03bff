// design_problem.cpp: problem TOML, scenario of a design, evaluation over the speed range.
#include "optim/design_problem.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>

#include "core/check.h"
#include "core/input_file.h"
#include "core/parameters.h"
#include "core/scenario.h"
#include "core/text.h"
#include "core/timer.h"
#include "core/toml_reader.h"
#include "optim/evaluation_text.h"
#include "optim/line_search.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& message) { throw InputError(message); }

std::string num(double x) { return fmt::format("{}", x); }

// Lower bounds of the variables (a [design] value below it is an error): all strictly
// positive except force_ref (>= 0, a valve that opens at once).
}  // namespace

namespace {
// The registry entry of design variable `index` (resolved once: the registry does not change).
const ParameterSpec& design_variable_spec(int index) {
  PAA_CHECK(index >= 0 && index < kNumDesignVariables, "a design variable in range");
  static const std::array<const ParameterSpec*, kNumDesignVariables> specs = [] {
    std::array<const ParameterSpec*, kNumDesignVariables> out{};
    for (int i = 0; i < kNumDesignVariables; ++i) {
      out[static_cast<size_t>(i)] = find_parameter(design_variable_key(i));
      PAA_CHECK(out[static_cast<size_t>(i)] != nullptr, "a design variable's registry key");
    }
    return out;
  }();
  return *specs[static_cast<size_t>(index)];
}
}  // namespace

const char* design_variable_name(int index) {
  return kDesignVariableNames.name(static_cast<DesignVariable>(index));
}

const char* design_variable_key(int index) {
  PAA_CHECK(index >= 0 && index < kNumDesignVariables, "a design variable in range");
  return kDesignVariables[static_cast<size_t>(index)].key;
}

const char* design_variable_unit(int index) { return design_variable_spec(index).unit.c_str(); }

const char* objective_name(Objective objective) { return kObjectiveNames.name(objective); }

std::pair<double, double> DesignProblem::mass_range() const {
  for (const UncertainParameter& u : uncertainty) {
    if (u.key != "problem.mass") continue;
    return u.relative ? std::pair{mass * (1.0 + u.min), mass * (1.0 + u.max)}
                      : std::pair{u.min, u.max};
  }
  return {mass, mass};
}

DesignProblem default_design_problem() {
  DesignProblem p;
  p.base = default_config();
  // The controller as built (issue 12): assumption, the stand's controller samples at 1 kHz
  // (its recordings run at 1 kHz) and the valve opens or closes 1 ms after its command (a
  // fast solenoid valve's dead time). No minimum dwell beyond the tick.
  p.base.controller.sample_period = 1e-3;
  p.base.controller.delay = 1e-3;
  p.mass = 3.0;
  p.speeds.clear();
  // Assumption (issue 12): goods of 2 to 4 kg (below) at 15 g within 90 mm cannot be stopped
  // from 5 m/s by any force that does not fall with the stroke: the light body must see at
  // most M_min a_lim until it stops, so the heavy one absorbs at most M_min v^2/2 +
  // M_max a_lim (s_lim - v^2/(2 a_lim)), which needs v <= 4.2 m/s; a constant force, v <=
  // 3.64 m/s, and with the device tolerances below 3.5 m/s is out of reach as well (measured:
  // results/optimize, issue 12). The robust default covers 1 to 3 m/s (5 points).
  for (int i = 0; i < 5; ++i) p.speeds.push_back(1.0 + 0.5 * i);  // 1..3 m/s
  p.stroke_limit = 0.09;
  p.deceleration_limit = 15.0 * kStandardGravity;
  p.pressure_limit = 3.0e6;
  const Geometry& g = p.base.device.geometry;
  const double swept = g.piston_area * g.stroke;  // [m^3] A1 s
  // Assumption (issue 3 leaves it to us): V_C0 in [1.1, 5] A1 s keeps >= 10 % of the swept
  // volume in C at the end stop; V_D0 in [2e-6, 5e-5] m^3 (D grows with z, never empties).
  p.bounds[kVarVolumeC0] = {1.1 * swept, 5.0 * swept};
  p.bounds[kVarVolumeD0] = {2e-6, 5e-5};
  p.bounds[kVarInitialPressure] = {0.15e6, 1.0e6};
  p.bounds[kVarValveArea] = {0.5e-6, 40e-6};
  p.bounds[kVarForceRef] = {20.0, 1500.0};
  p.bounds[kVarHysteresis] = {1.0, 100.0};
  p.objective = Objective::kMinAbsorbed;
  // The load and the device as built vary (issue 12); assumptions, uniform over each range:
  // the goods weigh 2 to 4 kg (M = 3 kg the centre); the fill pressure is set to +-5 % (a
  // regulator and gauge class 1.6 at 1 MPa); seal friction drifts +-30 % (wear, temperature,
  // lubrication); the valve's discharge coefficient is known to +-10 % (no flow test of each
  // valve); the heat transfer coefficient alpha to +-50 % (a correlation's scatter).
  auto relative = [&](const char* key, double tolerance) {
    UncertainParameter u;
    u.key = key;
    u.relative = true;
    u.min = -tolerance;
    u.max = tolerance;
    p.uncertainty.push_back(u);
  };
  UncertainParameter mass;
  mass.key = "problem.mass";
  mass.min = 2.0;
  mass.max = 4.0;
  p.uncertainty.push_back(mass);
  // In the order the file reader gives them back (TOML tables are read in key order).
  // The impact speed the adaptive controller reads its schedule at is measured to +-3 %
  // (assumption: a light barrier pair timed at 1 kHz over its spacing); an absolute offset of
  // the relative error controller.speed_error. The optimiser sets the threshold per sampled
  // speed (no measurement in the loop): the error acts in the worst-case search and the checks
  // of the adaptive design, whose controller reads the schedule.
  {
    UncertainParameter e;
    e.key = "controller.speed_error";
    e.min = -0.03;
    e.max = 0.03;
    p.uncertainty.push_back(e);
  }
  relative("device.discharge_coefficient", 0.10);
  relative("device.friction", 0.30);
  relative("device.heat_transfer_coefficient", 0.50);
  relative("initial.pressure", 0.05);
  p.source = "<built-in default>";
  return p;
}

DesignProblem ideal_relay_design_problem() {
  DesignProblem p = default_design_problem();
  p.base.controller.sample_period = 0.0;
  p.base.controller.delay = 0.0;
  p.uncertainty.clear();
  p.mass = 3.0;
  p.speeds.clear();
  for (int i = 0; i < 9; ++i) p.speeds.push_back(1.0 + 0.5 * i);  // 1..5 m/s, 9 points
  return p;
}

namespace {

// [problem] speeds: a count with speed_min and speed_max, or an explicit list.
std::vector<double> read_speeds(const TomlTable& pt) {
  // The registry's physical range of the config key a problem key stands for (core/parameters.h).
  auto ranged = [&](const std::string& where_text, double v) {
    const ParameterSpec& spec = *find_parameter("test.speed");
    if (std::string rule = physical_rule(spec, v); !rule.empty()) {
      fail(fmt::format("{} = {}: {}", where_text, num(v), rule));
    }
    return v;
  };
  std::vector<double> speeds;
  const toml::node* node = pt.node("speeds");
  if (node == nullptr) fail(fmt::format("{}: missing (required key)", pt.where("speeds")));
  if (const toml::array* list = node->as_array()) {
    if (pt.has("speed_min") || pt.has("speed_max")) {
      pt.fail("speeds", "an explicit list of speeds takes no speed_min / speed_max");
    }
    if (list->empty()) pt.fail("speeds", "must list at least one speed");
    for (size_t i = 0; i < list->size(); ++i) {
      const std::string w = fmt::format("{}[{}]", pt.at("speeds"), i);
      const double v = ranged(w, toml_number(*list->get(i), w));
      if (!speeds.empty() && !(v > speeds.back())) {
        fail(fmt::format("{} = {}: speeds must be strictly increasing", w, num(v)));
      }
      speeds.push_back(v);
    }
    return speeds;
  }
  const auto count = node->as_integer();
  if (!count) {
    pt.fail("speeds", fmt::format("must be an integer count or a list of numbers, got {}",
                                  toml_type_name(*node)));
  }
  const std::int64_t n = count->get();
  if (n < 1 || n > 1000) {
    pt.fail_value("speeds", std::to_string(n),
                  "must be an integer in [1, 1000] or a list of speeds");
  }
  const double lo = ranged(pt.at("speed_min"), pt.number("speed_min"));
  const double hi = ranged(pt.at("speed_max"), pt.number("speed_max"));
  if (hi < lo)
    pt.fail_value("speed_max", num(hi),
                  fmt::format("must be >= [problem] speed_min = {}", num(lo)));
  if (n == 1 && hi != lo) pt.fail_value("speeds", "1", "needs speed_min = speed_max (one speed)");
  if (n > 1 && hi == lo) {
    pt.fail_value("speeds", std::to_string(n), "speed_min = speed_max needs speeds = 1");
  }
  for (std::int64_t i = 0; i < n; ++i) {
    speeds.push_back(n == 1 ? lo : lo + (hi - lo) * static_cast<double>(i) / (n - 1));
  }
  return speeds;
}

// [design]: a number fixes a variable, [min, max] frees it; absent: fixed at the device
// tables' value.
void read_design(const TomlTable& dt, DesignProblem* p) {
  const Config& c = p->base;
  for (int i = 0; i < kNumDesignVariables; ++i) {
    const double v = design_variable_spec(i).get(c);
    p->bounds[i] = {v, v};
  }
  if (!dt.present()) return;
  for (auto&& [key, node] : *dt.table()) {
    const std::optional<DesignVariable> variable = kDesignVariableNames.find(key.str());
    const std::string w = dt.at(key.str());
    if (!variable) dt.fail(key.str(), "unknown key (allowed: " + kDesignVariableNames.list() + ")");
    const int index = *variable;
    VariableBounds b;
    if (const toml::array* a = node.as_array()) {
      if (a->size() != 2) {
        fail(
            fmt::format("{}: must be a number (fixed) or [min, max] (free), got an array of {} "
                        "elements",
                        w, a->size()));
      }
      b.min = toml_number(*a->get(0), w + "[0]");
      b.max = toml_number(*a->get(1), w + "[1]");
      if (b.min > b.max) {
        fail(fmt::format("{} = [{}, {}]: min must be <= max", w, num(b.min), num(b.max)));
      }
    } else {
      b.min = b.max = toml_number(node, w);
    }
    // Both ends inside the physical range of the config key the variable sets: the one rule,
    // the same as for a device table's value (an absent variable takes that value, so a
    // written problem must read back: valve_area = 0, a sealed gas spring, is valid).
    for (const auto& [end, v] : {std::pair<const char*, double>{"min", b.min}, {"max", b.max}}) {
      if (std::string rule = physical_rule(design_variable_spec(index), v); !rule.empty()) {
        fail(fmt::format("{}: {} = {}: {}", w, b.free() ? end : "value", num(v), rule));
      }
    }
    p->bounds[index] = b;
  }
}

// [uncertainty]: `table.key = spec` entries (TOML dotted keys, so a nested table per config
// table), spec one of
//   [min, max]                                  uniform, absolute
//   { relative = [lo, hi] }                     uniform, offsets of the nominal (-0.05 = -5 %)
//   { sigma = s, truncation = k, mean = m }     normal, absolute (mean: the nominal if absent)
//   { relative_sigma = s, truncation = k }      normal, relative to the nominal
// Keys: "problem.mass" or a registry key a study may set; a design variable's key only
// relatively (a tolerance of the design's value).
constexpr size_t kMaxUncertain = 8;  // 2^8 corners at most in the worst-case search

void add_uncertain(const std::string& where, UncertainParameter u, DesignProblem* p) {
  for (const UncertainParameter& v : p->uncertainty) {
    if (v.key == u.key) fail(fmt::format("{}: {} is uncertain twice", where, u.key));
  }
  const ParameterSpec* spec = find_parameter(u.key == "problem.mass" ? "test.mass" : u.key);
  if (u.key != "problem.mass" && (spec == nullptr || !spec->study)) {
    fail(fmt::format(
        "{}: unknown or not settable key (allowed: problem.mass or a registry key of "
        "[device], [gas], [ambient], [initial], [controller], [effects] a study may set)",
        where));
  }
  for (int i = 0; i < kNumDesignVariables; ++i) {
    if (u.key == design_variable_key(i) && !u.relative) {
      fail(
          fmt::format("{}: {} is a design variable: only a relative tolerance ({{ relative = "
                      "[lo, hi] }} or {{ relative_sigma = s, truncation = k }}) applies",
                      where, u.key));
    }
  }
  if (!(u.min < u.max)) {
    fail(fmt::format("{}: the range [{}, {}] must have min < max", where, num(u.min), num(u.max)));
  }
  if (u.relative) {
    if (!(u.min > -1.0 && u.max <= 10.0)) {
      fail(
          fmt::format("{}: relative range [{}, {}] must be within (-1, 10] (a factor 1 + offset "
                      "> 0)",
                      where, num(u.min), num(u.max)));
    }
  } else {
    for (double v : {u.min, u.max}) {
      if (std::string rule = physical_rule(*spec, v); !rule.empty()) {
        fail(fmt::format("{}: {} = {}: {}", where, u.key, num(v), rule));
      }
    }
  }
  if (p->uncertainty.size() >= kMaxUncertain) {
    fail(fmt::format("{}: at most {} uncertain parameters (2^{} corners)", where, kMaxUncertain,
                     kMaxUncertain));
  }
  p->uncertainty.push_back(std::move(u));
}

void read_uncertainty(const toml::table& root, const std::string& source, DesignProblem* p) {
  const toml::node* node = root.get("uncertainty");
  if (node == nullptr) return;
  if (!node->is_table()) {
    fail(fmt::format("{}: uncertainty: must be a table, got {}", source, toml_type_name(*node)));
  }
  for (auto&& [table, sub] : *node->as_table()) {
    const std::string table_key = "uncertainty." + std::string(table.str());
    const toml::table* entries = sub.as_table();
    if (entries == nullptr) {
      fail(
          fmt::format("{}: must be `table.key = spec` (e.g. device.friction = {{ relative = "
                      "[-0.3, 0.3] }}), got {}",
                      toml_position(root, source, table_key), toml_type_name(sub)));
    }
    for (auto&& [key, spec] : *entries) {
      UncertainParameter u;
      u.key = std::string(table.str()) + "." + std::string(key.str());
      // Named as the user wrote it, "[uncertainty] device.friction" (toml++ reads the dotted
      // key as a table "uncertainty.device" holding "friction").
      const toml::node* at = root.at_path(table_key + "." + std::string(key.str())).node();
      const std::string where =
          at != nullptr && at->source().begin
              ? fmt::format("{}:{}:{}: [uncertainty] {}", source, at->source().begin.line,
                            at->source().begin.column, u.key)
              : fmt::format("{}: [uncertainty] {}", source, u.key);
      if (const toml::array* a = spec.as_array()) {
        if (a->size() != 2) fail(fmt::format("{}: [min, max] needs two numbers", where));
        u.min = toml_number(*a->get(0), where + "[0]");
        u.max = toml_number(*a->get(1), where + "[1]");
      } else if (const toml::table* t = spec.as_table()) {
        const TomlTable st(source, table_key + "." + std::string(key.str()), t);
        st.allow({"relative", "sigma", "relative_sigma", "truncation", "mean"});
        if (st.has("relative")) {
          st.allow({"relative"}, " with relative = [lo, hi]");
          const std::vector<double> r = st.numbers("relative");
          if (r.size() != 2) st.fail("relative", "must be [lo, hi]");
          u.relative = true;
          u.min = r[0];
          u.max = r[1];
        } else {
          u.distribution = Distribution::kNormal;
          u.relative = st.has("relative_sigma");
          if (u.relative && (st.has("sigma") || st.has("mean"))) {
            st.fail("relative_sigma", "takes no sigma or mean (the mean is the nominal)");
          }
          const char* sigma_key = u.relative ? "relative_sigma" : "sigma";
          u.sigma = st.number(sigma_key);
          if (!(u.sigma > 0)) st.fail_value(sigma_key, num(u.sigma), "must be > 0");
          u.truncation = st.number("truncation");
          if (!(u.truncation > 0 && u.truncation <= 6)) {
            st.fail_value("truncation", num(u.truncation),
                          "must be in (0, 6] (standard deviations either side of the mean)");
          }
          if (!u.relative) {
            const ParameterSpec* ps = find_parameter(u.key == "problem.mass" ? "test.mass" : u.key);
            if (ps == nullptr) fail(fmt::format("{}: unknown key", where));
            u.mean = st.has("mean")            ? st.number("mean")
                     : u.key == "problem.mass" ? p->mass
                                               : uncertain_nominal(u, p->base);
          }
          u.min = u.mean - u.truncation * u.sigma;
          u.max = u.mean + u.truncation * u.sigma;
        }
      } else {
        fail(
            fmt::format("{}: must be [min, max] or an inline table ({{ relative = [lo, hi] }}, "
                        "{{ sigma = s, truncation = k }}, {{ relative_sigma = s, truncation = k "
                        "}}), got {}",
                        where, toml_type_name(spec)));
      }
      add_uncertain(where, std::move(u), p);
    }
  }
}

}  // namespace

DesignProblem parse_design_problem(std::string_view toml_text, const std::string& source,
                                   const std::string& base_dir, const Overrides& overrides) {
  toml::table root = parse_toml(toml_text, source, TomlSyntax::kArrays);
  apply_overrides(root, overrides, source);
  std::vector<std::string> override_texts;
  for (const Override& o : overrides) override_texts.push_back(o.text);
  const toml::node* problem_node = root.get("problem");
  const toml::node* design_node = root.get("design");
  if (problem_node == nullptr) fail(fmt::format("{}: [problem]: missing table (required)", source));
  if (!problem_node->is_table()) {
    fail(
        fmt::format("{}: problem: must be a table, got {}", source, toml_type_name(*problem_node)));
  }
  if (design_node != nullptr && !design_node->is_table()) {
    fail(fmt::format("{}: design: must be a table, got {}", source, toml_type_name(*design_node)));
  }
  if (root.get("test") != nullptr) {
    fail(
        fmt::format("{}: [test]: not allowed in a design problem (the impacts come from "
                    "[problem] mass and speeds)",
                    source));
  }
  // The device tables are read by core/config.h's reader from the parsed file itself (same
  // rules, same messages, this file's lines and columns).
  ConfigTableOptions table_options;
  table_options.other_tables = {"problem", "design", "uncertainty"};
  table_options.test_table = false;
  DesignProblem p;
  p.base = parse_config_table(root, source, base_dir, table_options);
  p.base.source_hash = text_hash(toml_text);
  p.base.overrides = override_texts;
  p.source = source;
  const TomlTable pt(source, "problem", problem_node->as_table());
  pt.allow({"mass", "speed_min", "speed_max", "speeds", "stroke_limit", "deceleration_limit",
            "pressure_limit", "objective", "max_valve_switches", "rtol", "safety_margin"});
  auto positive = [&](std::string_view key) {
    const double v = pt.number(key);
    if (!(v > 0)) pt.fail_value(key, num(v), "must be > 0");
    return v;
  };
  // mass = M, or mass = [min, max]: a uniform range (robust design), M its centre.
  std::optional<UncertainParameter> mass_range;
  if (const toml::node* m = pt.node("mass"); m != nullptr && m->is_array()) {
    const std::vector<double> r = pt.numbers("mass");
    if (r.size() != 2) pt.fail("mass", "must be a number or [min, max]");
    for (double v : r) {
      if (std::string rule = physical_rule(*find_parameter("test.mass"), v); !rule.empty()) {
        pt.fail_value("mass", num(v), rule);
      }
    }
    if (!(r[0] < r[1])) pt.fail("mass", "[min, max] must have min < max");
    UncertainParameter u;
    u.key = "problem.mass";
    u.min = r[0];
    u.max = r[1];
    mass_range = u;
    p.mass = 0.5 * (r[0] + r[1]);
  } else {
    const double mass = pt.number("mass");
    if (std::string rule = physical_rule(*find_parameter("test.mass"), mass); !rule.empty()) {
      pt.fail_value("mass", num(mass), rule);
    }
    p.mass = mass;
  }
  p.stroke_limit = positive("stroke_limit");
  p.deceleration_limit = positive("deceleration_limit");
  p.pressure_limit = positive("pressure_limit");
  const double stroke = p.base.device.geometry.stroke;
  if (p.stroke_limit > stroke) {
    pt.fail_value("stroke_limit", num(p.stroke_limit),
                  fmt::format("must be <= [device] stroke = {}", num(stroke)));
  }
  p.speeds = read_speeds(pt);
  if (std::optional<std::string> objective = pt.optional_string("objective")) {
    p.objective = kObjectiveNames.parse(*objective, pt.at("objective"));
  }
  p.max_valve_switches = pt.integer_or("max_valve_switches", p.max_valve_switches, 1, 1000000);
  if (pt.has("rtol")) {
    p.rtol = pt.number("rtol");
    // 1e-14: below it no double-precision integrator can keep the error (the fast path would
    // take ever smaller steps, CVODE refuses).
    if (!(p.rtol >= 1e-14 && p.rtol <= 1e-3))
      pt.fail_value("rtol", num(p.rtol), "must be in [1e-14, 1e-3]");
  }
  if (pt.has("safety_margin")) {
    p.safety_margin = pt.number("safety_margin");
    if (!(p.safety_margin >= 0 && p.safety_margin <= 0.1)) {
      pt.fail_value("safety_margin", num(p.safety_margin), "must be in [0, 0.1]");
    }
  }
  const TomlTable dt(source, "design", design_node ? design_node->as_table() : nullptr);
  read_design(dt, &p);
  if (mass_range) add_uncertain(pt.at("mass"), *mass_range, &p);
  read_uncertainty(root, source, &p);
  const Config& c = p.base;
  // Geometry rule of core/config.h for every admissible V_C0: C must not empty at z = s.
  const double swept = c.device.geometry.piston_area * c.device.geometry.stroke;
  if (!(p.bounds[kVarVolumeC0].min > swept)) {
    fail(
        fmt::format("{}: volume_C0 min = {}: must be > [device] piston_area * stroke = {} "
                    "(chamber C would empty)",
                    dt.where("volume_C0"), num(p.bounds[kVarVolumeC0].min), num(swept)));
  }
  // A sealed gas spring (valve_area = 0) is valid, an ideal relay with dF = 0 is not: the
  // hysteresis rule of core/config.h for the variables.
  if (c.controller.sample_period == 0 && p.bounds[kVarValveArea].max > 0 &&
      !(p.bounds[kVarHysteresis].min > 0)) {
    fail(
        fmt::format("{}: must be > 0 when [controller] sample_period = 0 (an ideal relay with "
                    "zero hysteresis switches infinitely often)",
                    dt.where("hysteresis")));
  }
  return p;
}

DesignProblem load_design_problem(const std::string& path, const Overrides& overrides) {
  const std::string text = read_input_file(path, kProblemFile);
  const fs::path dir = fs::path(path).parent_path();
  return parse_design_problem(text, path, dir.empty() ? "." : dir.string(), overrides);
}

DesignProblem load_design_problem_or(const std::string& path, const Overrides& overrides,
                                     DesignProblem (*fallback)()) {
  if (!path.empty()) return load_design_problem(path, overrides);
  const DesignProblem built_in = fallback();
  if (overrides.empty()) return built_in;
  DesignProblem p =
      parse_design_problem(design_problem_toml(built_in), built_in.source, ".", overrides);
  p.base.source_hash.clear();  // not a file
  return p;
}

std::string design_problem_toml(const DesignProblem& p) {
  // Device tables via core/config.h's writer, without its [test] table.
  std::string device = to_toml(p.base);
  device = device.substr(0, device.find("\n[test]"));
  // The controller's keys explained where they are (the built-in values are assumptions).
  const std::string controller_note =
      "[controller]\n"
      "# sample_period [s]: the relay decides every T_s (0 = an ideal continuous relay); delay\n"
      "# [s]: the valve's dead time after a command; min_dwell [s] (optional): least time\n"
      "# between two commands. Built-in problem: T_s = 1 ms and delay = 1 ms, assumptions (the\n"
      "# stand's controller samples at 1 kHz, a fast solenoid valve's dead time), no dwell.\n";
  if (const size_t at = device.find("[controller]\n"); at != std::string::npos) {
    device.replace(at, std::string("[controller]\n").size(), controller_note);
  }
  std::string out = device + "\n\n";
  if (p.source == "<built-in default>") {
    out +=
        "# The built-in problem's load and tolerances (assumptions, issue 12): goods of 2 to 4 "
        "kg;\n"
        "# fill pressure +-5 % (regulator and gauge), seal friction +-30 % (wear, temperature),\n"
        "# C_d +-10 % (no flow test of each valve), alpha +-50 % (a correlation's scatter), all\n"
        "# uniform. Speeds 1 to 3 m/s: 15 g within 90 mm cannot stop 2 to 4 kg from 5 m/s (any\n"
        "# force that does not fall with the stroke needs v <= 4.2 m/s, a constant one 3.64 "
        "m/s).\n";
  }
  out += "[problem]\n";
  const UncertainParameter* mass_u = nullptr;
  for (const UncertainParameter& u : p.uncertainty) {
    if (u.key == "problem.mass" && !u.relative && u.distribution == Distribution::kUniform)
      mass_u = &u;
  }
  if (mass_u) {
    out += fmt::format("mass = [{}, {}]  # [kg] a uniform range: every mass in it\n",
                       toml_float(mass_u->min), toml_float(mass_u->max));
  } else {
    out += fmt::format("mass = {}\n", toml_float(p.mass));
  }
  out += "speeds = [";
  for (size_t i = 0; i < p.speeds.size(); ++i) {
    out += (i ? ", " : "") + toml_float(p.speeds[i]);
  }
  out += "]  # [m/s]\n";
  out += fmt::format("stroke_limit = {}  # [m]\n", toml_float(p.stroke_limit));
  out += fmt::format("deceleration_limit = {}  # [m/s^2]\n", toml_float(p.deceleration_limit));
  out += fmt::format("pressure_limit = {}  # [Pa] absolute\n", toml_float(p.pressure_limit));
  out += fmt::format("objective = \"{}\"\n", objective_name(p.objective));
  out += fmt::format("max_valve_switches = {}  # [-] per impact, a limit like the others\n",
                     p.max_valve_switches);
  out += fmt::format("rtol = {}\n", toml_float(p.rtol));
  out += fmt::format("safety_margin = {}  # [-] kept on every limit on the fast path\n",
                     toml_float(p.safety_margin));
  if (p.uncertainty.size() > (mass_u ? 1u : 0u)) {
    out +=
        "\n# The uncertain parameters: key = [min, max] (uniform, absolute), { relative = [lo, hi] "
        "}\n# (uniform, offsets of the nominal), { sigma = s, truncation = k, mean = m } or\n"
        "# { relative_sigma = s, truncation = k } (normal, truncated at k sigma).\n[uncertainty]\n";
    for (const UncertainParameter& u : p.uncertainty) {
      if (&u == mass_u) continue;
      if (u.distribution == Distribution::kUniform) {
        out += u.relative
                   ? fmt::format("{} = {{ relative = [{}, {}] }}\n", u.key, toml_float(u.min),
                                 toml_float(u.max))
                   : fmt::format("{} = [{}, {}]\n", u.key, toml_float(u.min), toml_float(u.max));
      } else {
        out += u.relative
                   ? fmt::format("{} = {{ relative_sigma = {}, truncation = {} }}\n", u.key,
                                 toml_float(u.sigma), toml_float(u.truncation))
                   : fmt::format("{} = {{ mean = {}, sigma = {}, truncation = {} }}\n", u.key,
                                 toml_float(u.mean), toml_float(u.sigma), toml_float(u.truncation));
      }
    }
  }
  out += "\n[design]  # a number fixes a variable, [min, max] frees it\n";
  for (int i = 0; i < kNumDesignVariables; ++i) {
    const VariableBounds& b = p.bounds[i];
    if (b.free()) {
      out += fmt::format("{} = [{}, {}]  # [{}]\n", design_variable_name(i), toml_float(b.min),
                         toml_float(b.max), design_variable_unit(i));
    } else {
      out += fmt::format("{} = {}  # [{}]\n", design_variable_name(i), toml_float(b.min),
                         design_variable_unit(i));
    }
  }
  return out;
}

std::vector<std::string> infeasibility_reasons(const DesignProblem& p) {
  std::vector<std::string> reasons;
  // Every sampled speed must keep the limits, except with the max_speed objective, which only
  // needs the lowest one.
  const double v = p.objective == Objective::kMaxSpeed ? p.speeds.front() : p.speeds.back();
  // MODEL.md 6: the ideal rectangular force-stroke curve is the least peak force that stops
  // the body within the stroke, a = v^2 / (2 s).
  const double ideal = v * v / (2.0 * p.stroke_limit);
  if (p.deceleration_limit < ideal) {
    reasons.push_back(fmt::format(
        "deceleration_limit = {:.6g} m/s^2 ({:.4g} g) cannot be met: stopping {:.6g} m/s within "
        "stroke_limit = {:.6g} m needs at least v^2/(2 s) = {:.6g} m/s^2 ({:.4g} g), {:.4g} % more "
        "than the limit (ideal rectangular force; any real absorber needs more)",
        p.deceleration_limit, p.deceleration_limit / kStandardGravity, v, p.stroke_limit, ideal,
        ideal / kStandardGravity, 100.0 * (ideal / p.deceleration_limit - 1.0)));
  }
  const double p0 = p.bounds[kVarInitialPressure].min;
  if (p.pressure_limit < p0) {
    reasons.push_back(fmt::format(
        "pressure_limit = {:.6g} Pa cannot be met: the smallest admissible initial pressure is "
        "{:.6g} Pa, {:.4g} % above the limit",
        p.pressure_limit, p0, 100.0 * (p0 / p.pressure_limit - 1.0)));
  }
  return reasons;
}

Config design_config(const DesignProblem& p, const DesignPoint& x, double speed) {
  Config c = p.base;
  for (int i = 0; i < kNumDesignVariables; ++i)
    design_variable_spec(i).set(&c, x[static_cast<size_t>(i)]);
  c.drive = DriveSpec{};
  c.drive.kind = DriveKind::kImpact;
  c.drive.impact.mass = p.mass;
  c.drive.impact.speed = speed;
  return c;
}

Scenario design_scenario(const DesignProblem& p, const DesignPoint& x, double speed) {
  return make_scenario(design_config(p, x, speed));
}

DesignPoint initial_point(const DesignProblem& p) {
  DesignPoint x;
  for (int i = 0; i < kNumDesignVariables; ++i) x[i] = 0.5 * (p.bounds[i].min + p.bounds[i].max);
  return x;
}

double SpeedEvaluation::violation() const {
  if (feasible) return 0.0;
  const double r = required_margin;
  if (status != Status::kOk) return 3.0 * (r + 1.0) + 3.0;  // failed run: every margin -1
  // The margins of the figures the run defines (figures.h: a bottomed-out or time-limited
  // impact has no peak deceleration or pressure).
  double v = 0.0;
  if (figures.stroke_used) v += std::max(0.0, r - margin_stroke);
  if (figures.peak_deceleration) v += std::max(0.0, r - margin_deceleration);
  if (figures.peak_pressure) v += std::max(0.0, r - margin_pressure);
  if (figures.bottomed_out) v += 1.0 + figures.speed_at_end_stop.value_or(speed) / speed;
  // Switches are counted, not measured: no safety margin, the limit itself.
  v += std::max(0.0, -margin_switches);
  // Feasible margins but a time-limit end (still in contact): a unit violation.
  return v > 0.0 ? v : 1.0;
}

// ---------------------------------------------------------------------------------------
// DesignEvaluator

DesignEvaluator::DesignEvaluator(const DesignProblem& problem, unsigned threads,
                                 IntegratorKind integrator)
    : problem_(problem),
      integrator_(integrator),
      required_margin_(integrator == IntegratorKind::kFast ? problem.safety_margin : 0.0),
      pool_(std::make_unique<WorkerPool>(static_cast<int>(threads))) {}

DesignEvaluator::~DesignEvaluator() = default;

SpeedEvaluation DesignEvaluator::evaluate_speed(const DesignPoint& x, double speed,
                                                Trajectory* trajectory) const {
  if (problem_.cases.empty()) return evaluate_case(x, speed, nullptr, trajectory);
  SpeedEvaluation env;
  int n = static_cast<int>(problem_.cases.size());
  double absorbed_sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const SpeedEvaluation e =
        evaluate_case(x, speed, &problem_.cases[k], k == 0 ? trajectory : nullptr);
    absorbed_sum += e.figures.absorbed_fraction.value_or(0.0);
    if (k == 0) {
      env = e;
      if (!env.feasible) {
        n = 1;
        break;
      }
      continue;
    }
    // The envelope: a failed case makes the whole impact failed (its status, margins -1).
    if (e.status != Status::kOk && env.status == Status::kOk) {
      env.status = e.status;
      env.outcome = e.outcome;
    }
    auto worse = [&](double candidate, double* current, int index) {
      if (candidate < *current) {
        *current = candidate;
        env.worst_case[index] = k;
      }
    };
    worse(e.margin_stroke, &env.margin_stroke, 0);
    worse(e.margin_deceleration, &env.margin_deceleration, 1);
    worse(e.margin_pressure, &env.margin_pressure, 2);
    env.margin_switches = std::min(env.margin_switches, e.margin_switches);
    env.valve_switches = std::max(env.valve_switches, e.valve_switches);
    ImpactFigures& f = env.figures;
    const ImpactFigures& g = e.figures;
    // Undefined in one case: undefined in the envelope (its margin is -1 already).
    auto larger = [](std::optional<double>& a, const std::optional<double>& b) {
      a = a && b ? std::optional<double>(std::max(*a, *b)) : std::nullopt;
    };
    auto smaller = [](std::optional<double>& a, const std::optional<double>& b) {
      a = a && b ? std::optional<double>(std::min(*a, *b)) : std::nullopt;
    };
    larger(f.stroke_used, g.stroke_used);
    larger(f.peak_deceleration, g.peak_deceleration);
    larger(f.peak_pressure, g.peak_pressure);
    larger(f.peak_force, g.peak_force);
    larger(f.rebound_speed, g.rebound_speed);
    const double absorbed_before = f.absorbed_fraction.value_or(0.0);
    smaller(f.absorbed_fraction, g.absorbed_fraction);
    if (g.absorbed_fraction.value_or(0.0) < absorbed_before) env.worst_case[3] = k;
    smaller(f.force_stroke_efficiency, g.force_stroke_efficiency);
    if (g.bottomed_out && !f.bottomed_out) {
      f.bottomed_out = true;
      f.speed_at_end_stop = g.speed_at_end_stop;
      env.outcome = e.outcome;
    }
    env.feasible = env.feasible && e.feasible;
    // An infeasible case decides feasibility: the rest are not run (the envelope's violation
    // is then a lower bound, still > 0). The working set lists the worst cases first.
    if (!env.feasible) {
      n = k + 1;
      break;
    }
  }
  env.cases = n;
  env.mean_absorbed = absorbed_sum / n;
  return env;
}

SpeedEvaluation DesignEvaluator::evaluate_case(const DesignPoint& x, double speed,
                                               const UncertainCase* c,
                                               Trajectory* trajectory) const {
  SpeedEvaluation e;
  e.speed = speed;
  e.force_ref = x[kVarForceRef];
  e.required_margin = required_margin_;
  Config config = design_config(problem_, x, speed);
  if (c) apply_case(problem_.uncertainty, *c, &config);
  const Scenario sc = make_scenario(config);
  SimulationOptions opt;
  opt.integrator = integrator_;
  opt.settings.rtol =
      integrator_ == IntegratorKind::kCvode ? std::min(problem_.rtol, 1e-9) : problem_.rtol;
  opt.max_valve_switches = problem_.switch_cap();
  const double t0 = now_seconds();
  const SimulationResult r = simulate(sc, opt, trajectory);
  counters_.microseconds += static_cast<long>(1e6 * (now_seconds() - t0));
  ++counters_.simulations;
  e.status = r.status;
  e.outcome = r.outcome;
  e.valve_switches = r.valve_switches;
  if (!r.ok()) {
    ++counters_.failures;
    if (r.status == Status::kTooManySwitches) ++counters_.too_many_switches;
    return e;  // margins stay -1: infeasible, never NaN
  }
  e.figures = r.impact_figures;
  e.mean_absorbed = e.figures.absorbed_fraction.value_or(0.0);
  // Normalised margins; an undefined figure (figures.h) leaves its margin at -1.
  const auto margin = [](double limit, const std::optional<double>& value) {
    return value ? (limit - *value) / limit : -1.0;
  };
  e.margin_stroke = margin(problem_.stroke_limit, e.figures.stroke_used);
  e.margin_deceleration = margin(problem_.deceleration_limit, e.figures.peak_deceleration);
  e.margin_pressure = margin(problem_.pressure_limit, e.figures.peak_pressure);
  const double switch_limit = static_cast<double>(problem_.max_valve_switches);
  e.margin_switches = (switch_limit - static_cast<double>(e.valve_switches)) / switch_limit;
  // Only an impact that stopped the body inside the stroke can be feasible (a bottomed-out or
  // time-limited one is not a stop).
  e.feasible = stopped_the_body(r.outcome) && e.margin_stroke >= required_margin_ &&
               e.margin_deceleration >= required_margin_ && e.margin_pressure >= required_margin_ &&
               e.valve_switches <= problem_.max_valve_switches;
  return e;
}

void DesignEvaluator::aggregate(DesignEvaluation* ev) const {
  const auto& s = ev->speeds;
  ev->violation = 0.0;
  for (const SpeedEvaluation& e : s) ev->violation += e.violation();
  ev->feasible = ev->violation == 0.0;
  ev->mean_absorbed = 0.0;
  for (const SpeedEvaluation& e : s) ev->mean_absorbed += e.mean_absorbed / s.size();
  auto absorbed = [](const SpeedEvaluation& e) {
    return e.figures.absorbed_fraction.value_or(0.0);  // 0 where undefined (failed, bottomed)
  };
  switch (problem_.objective) {
    case Objective::kMinAbsorbed: {
      double m = std::numeric_limits<double>::infinity();
      for (const SpeedEvaluation& e : s) m = std::min(m, absorbed(e));
      ev->objective = m;
      break;
    }
    case Objective::kMeanAbsorbed: {
      double sum = 0.0;
      for (const SpeedEvaluation& e : s) sum += absorbed(e);
      ev->objective = sum / static_cast<double>(s.size());
      break;
    }
    case Objective::kMaxSpeed: {
      // The largest sampled speed up to which every impact keeps every limit, plus a slope
      // towards the next speed: spacing * 1 / (1 + its violation), so that the optimiser sees
      // progress before the next speed is reached (a value in [v_k, v_k+1)).
      double best = 0.0;
      size_t k = 0;
      while (k < s.size() && s[k].feasible) best = s[k++].speed;
      if (k < s.size()) {
        const double previous = k == 0 ? 0.0 : s[k - 1].speed;
        best = previous + 0.5 * (s[k].speed - previous) / (1.0 + s[k].violation());
      }
      ev->objective = best;
      ev->violation = 0.0;  // no constraint: the objective measures the limits
      ev->feasible = !s.empty() && s[0].feasible;
      break;
    }
  }
}

void DesignEvaluator::distributed_loop(
    long n, const LocalFor& local_for, const std::function<void(long)>& body,
    const std::function<std::string(long)>& encode,
    const std::function<void(long, std::string_view)>& decode) const {
  const LocalFor on_pool = [this](long m, const std::function<void(long)>& f) {
    pool_->parallel_for(m, f);
  };
  const LocalFor& run = local_for ? local_for : on_pool;
  if (process_count() == 1) return run(n, body);
  // What this rank's share added to the counters, summed over the ranks in the loop's message.
  EvaluationCounters& c = counters_;
  const long before[4] = {c.simulations, c.too_many_switches, c.failures, c.microseconds};
  const std::vector<long> added = distributed_for(n, run, body, encode, decode, [&] {
    return std::vector<long>{c.simulations - before[0], c.too_many_switches - before[1],
                             c.failures - before[2], c.microseconds - before[3]};
  });
  c.simulations = before[0] + added.at(0);
  c.too_many_switches = before[1] + added.at(1);
  c.failures = before[2] + added.at(2);
  c.microseconds = before[3] + added.at(3);  // summed over the processes' threads
}

void DesignEvaluator::for_each_speed(std::vector<SpeedEvaluation>* out,
                                     const std::function<void(long)>& body) const {
  distributed_loop(
      static_cast<long>(out->size()), nullptr, body,
      [out](long i) { return speed_evaluation_text((*out)[i], true); },
      [out](long i, std::string_view text) {
        PAA_CHECK(read_speed_evaluation(text, true, &(*out)[i]),
                  "a speed's evaluation from another MPI rank does not read");
      });
}

DesignEvaluation DesignEvaluator::evaluate_fixed(const DesignPoint& x) const {
  DesignEvaluation ev;
  ev.speeds.resize(problem_.speeds.size());
  for_each_speed(&ev.speeds, [&](long i) { ev.speeds[i] = evaluate_speed(x, problem_.speeds[i]); });
  aggregate(&ev);
  return ev;
}

DesignEvaluation DesignEvaluator::evaluate_schedule(const DesignPoint& x,
                                                    const std::vector<double>& force_refs) const {
  DesignEvaluation ev;
  ev.speeds.resize(problem_.speeds.size());
  for_each_speed(&ev.speeds, [&](long i) {
    DesignPoint xi = x;
    xi[kVarForceRef] = force_refs.at(i);
    ev.speeds[i] = evaluate_speed(xi, problem_.speeds[i]);
  });
  aggregate(&ev);
  return ev;
}

DesignEvaluation DesignEvaluator::evaluate_adaptive(const DesignPoint& x) const {
  DesignEvaluation ev;
  ev.speeds.resize(problem_.speeds.size());
  for_each_speed(&ev.speeds, [&](long i) { ev.speeds[i] = best_force_ref(x, problem_.speeds[i]); });
  aggregate(&ev);
  return ev;
}

namespace {
// Inner-search score: feasible runs by absorbed fraction, infeasible ones below every
// feasible one by their violation.
double inner_score(const SpeedEvaluation& e) {
  return e.feasible ? *e.figures.absorbed_fraction : -1.0 - e.violation();
}
double outer_score(const DesignEvaluation& e) {
  return e.feasible ? e.objective : -1.0 - e.violation;
}

// The 1-D search over force_ref shared by both inner searches (design_problem.h,
// best_force_ref; optim/line_search.h scan_golden_max): `score(f)` evaluates a threshold and
// keeps its own best; the grids are over [b.min, b.max] and over the window [lo, hi], then two
// local rounds and the golden section on the best +- 2 spacings.
void search_force_ref(const VariableBounds& b, double lo, double hi, int scan_points,
                      int golden_steps, const std::function<double(double)>& score) {
  ScanGoldenSearch s;
  s.min = b.min;
  s.max = b.max;
  s.window_lo = lo;
  s.window_hi = hi;
  s.points = std::max(3, scan_points);
  s.local_rounds = 2;
  s.bracket = 2.0;
  s.golden_steps = golden_steps;
  scan_golden_max(s, score);
}
}  // namespace

std::pair<double, double> DesignEvaluator::force_window(const DesignPoint& x, double speed) const {
  const VariableBounds b = problem_.bounds[kVarForceRef];
  // Window where an ideal force lies: at least the mean force that stops v within the stroke
  // limit (friction helps, the relay band is 2 dF wide), at most the force of the deceleration
  // limit. Assumption: the gas force settles into the relay band [F_ref - dF, F_ref + dF].
  const double f_f = problem_.base.device.friction;
  const double dF = x[kVarHysteresis];
  // Robust: the heaviest body needs the most force, the lightest allows the least.
  const auto [m_min, m_max] = problem_.mass_range();
  double lo = m_max * speed * speed / (2.0 * problem_.stroke_limit) - f_f - 3 * dF;
  double hi = m_min * problem_.deceleration_limit - f_f + dF;
  if (lo > hi) std::swap(lo, hi);  // no force keeps both for every mass: scan between them
  return {std::clamp(lo, b.min, b.max), std::clamp(hi, b.min, b.max)};
}

SpeedEvaluation DesignEvaluator::best_force_ref(const DesignPoint& x, double speed) const {
  const VariableBounds b = problem_.bounds[kVarForceRef];
  DesignPoint xi = x;
  if (!b.free()) {
    xi[kVarForceRef] = b.min;
    return evaluate_speed(xi, speed);
  }
  SpeedEvaluation best;
  bool have = false;
  const auto [lo, hi] = force_window(x, speed);
  search_force_ref(b, lo, hi, scan_points, golden_steps, [&](double f) {
    xi[kVarForceRef] = f;
    SpeedEvaluation e = evaluate_speed(xi, speed);
    const double s = inner_score(e);
    if (!have || s > inner_score(best) || (s == inner_score(best) && f < best.force_ref)) {
      best = e;
      have = true;
    }
    return s;
  });
  return best;
}

DesignEvaluation DesignEvaluator::best_shared_force_ref(const DesignPoint& x,
                                                        DesignPoint* best_point) const {
  const VariableBounds b = problem_.bounds[kVarForceRef];
  DesignPoint xi = x;
  DesignEvaluation best;
  double best_s = 0.0;
  bool have = false;
  auto consider = [&](double f) {
    xi[kVarForceRef] = f;
    DesignEvaluation e = evaluate_fixed(xi);
    const double s = outer_score(e);
    if (!have || s > best_s || (s == best_s && f < best.speeds.front().force_ref)) {
      best = std::move(e);
      best_s = s;
      have = true;
      if (best_point) *best_point = xi;
    }
    return s;
  };
  if (!b.free()) {
    consider(b.min);
    return best;
  }
  // The top speed's window: the hardest impact of the range.
  const auto [lo, hi] = force_window(x, problem_.speeds.back());
  search_force_ref(b, lo, hi, scan_points, golden_steps, consider);
  return best;
}

}  // namespace paa
