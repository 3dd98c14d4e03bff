// config.h: TOML -> device, initial state, controller, test and effects (the tables and keys
// of RECORDINGS.md; the [test] drive table and [effects] below).
//
// Every key is checked: an unknown table or key, a wrong type, a missing required key or a
// value outside its physical range (core/parameters.h, the one registry of the ranges) throws
// InputError whose message names the file, the line and column of the value, the key, the
// rule broken and the unit the value was probably given in, e.g.
//   "a.toml:12:12: [initial] pressure = 5: must be >= 1000 Pa (an absolute pressure: ...);
//    was it given in bar (5 bar = 500000 Pa)?".
// A value that is possible but implausible (outside the registry's plausible range, an initial
// pressure below ambient, a valve area above the piston area, ...) is a warning kept in
// Config::warnings, worded the same way: the commands print them on stderr and write them into
// their reports.
// Nothing is half-read: a Config is returned whole or an exception is thrown.
//
// Two levels of strictness:
// - The project's own files (parse_config, load_config): every TABLE is optional and an absent
//   one keeps default_config()'s values; a table that is present must be complete: its keys
//   are required as in a recording (only piston_area, the per-chamber initial values,
//   sample_period, delay, min_dwell, speed_error, note, impact max_time and kinematic recording
//   are optional; [controller.force_ref_schedule] is an optional table of quoted measured
//   impact speeds [m/s] = F_ref [N], the adaptive schedule, core/device.h). No table is ever
//   half-defaulted.
// - A recording's NAME.toml (parse_config_strict, used by load_recording): every table is
//   required too, [test] drive must be "kinematic" and takes no `recording` key (z(t) is always
//   the NAME.csv beside it, which load_recording reads once and sets as the table drive).
// An optional [effects] table (not in a recording) holds a sub-table per effect id of the registry
// (core/effects.h) with its parameters, e.g. [effects.seal_leakage] leak_area = 4e-8: an unknown
// id or parameter is an error, each value has the registry's ranges, and a parameter left out
// is 0 (that part of the effect off); to_toml writes the effects that are on.
// Tables and keys are those of RECORDINGS.md, with [test] drive = "sine" (amplitude, frequency,
// cycles) | "triangle" (amplitude, speed, cycles) | "impact" (mass, speed, max_time = 10) |
// "kinematic" (recording = "file.csv" relative to the toml's folder; default: the csv beside
// the toml with the same stem, read with parse_recording_csv into a table drive of (t, z)).
// Integers are accepted for floating values; cycles must be an integer in [1, 100000].
// Rules: each key's physical range (core/parameters.h: e.g. bore 1 mm to 1 m, absolute pressures
// 1 kPa to 100 MPa, temperatures 100 K to 1000 K, 0 < discharge_coefficient <= 1, 1 < kappa <=
// 1.7, valve_area >= 0 with 0 = sealed gas spring); piston_area defaults to pi bore^2 / 4;
// rod_area < piston_area; volume_C0 - piston_area * stroke > 0; hysteresis > 0 when
// sample_period = 0 and valve_area > 0; 2 amplitude <= stroke.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/device.h"
#include "core/drives.h"
#include "core/effects.h"
#include "core/input_error.h"
#include "core/overrides.h"
#include "core/toml_reader.h"

namespace paa {

struct Config {
  Device device;
  EffectValues effects;  // [effects.<id>] tables (core/effects.h); all 0 without them
  InitialState initial;
  Controller controller;
  DriveSpec drive;
  std::string note;  // [test] note
  // [test] acquisition (recordings only, RECORDINGS.md): the name of the measurement chain a
  // recording was made with. Recordings of a set with the same non-empty name were made
  // together (one logger, one session) and share the acquisition-domain effects (core/effects.h,
  // e.g. channel_delay); without it each recording has its own.
  std::string acquisition;
  std::string source;  // the file it came from, "<built-in default>" otherwise
  // Provenance: the FNV-1a hash of the file's text (core/text.h text_hash; empty for the
  // built-in default) and the --set overrides applied to it (core/overrides.h), as given.
  std::string source_hash;
  std::vector<std::string> overrides;
  // Implausible but possible values found when reading, one line each ("a.toml:3:9: [initial]
  // pressure = 20000: below the ambient pressure ..."); empty for default_config().
  std::vector<std::string> warnings;
};

// How parse_config_table treats the tables of a file that holds more than
// a config (a study or problem file).
struct ConfigTableOptions {
  std::vector<std::string> other_tables;  // the caller's own tables: skipped, listed as allowed
  bool test_table = true;                 // [test] allowed (a design problem has none)
};

// The paper's device (MODEL.md table) on the default impact: M = 5 kg, v0 = 5 m/s,
// F_ref = 600 N, dF = 10 N, p_init = 0.5 MPa and T = 292 K in both chambers.
Config default_config();

// Parses TOML text; `source` names it in messages. `base_dir` resolves a relative
// [test] recording path. `overrides` (core/overrides.h: --set table.key=value) replace values
// of the text before it is read, under the same rules. Throws InputError.
Config parse_config(std::string_view toml_text, const std::string& source,
                    const std::string& base_dir = ".", const Overrides& overrides = {});

// As parse_config, for a recording's NAME.toml (RECORDINGS.md): every table and every key it
// marks required must be present, and [test] drive must be "kinematic"; the table drive is left
// empty (load_recording fills it from the csv beside). `overrides` (--set) replace values of the
// parsed text first, as in parse_config, and are recorded in Config::overrides. Throws
// InputError.
Config parse_config_strict(std::string_view toml_text, const std::string& source,
                           const std::string& base_dir, const Overrides& overrides = {});

// The config tables of a parsed file (a study or problem file, parsed whole by parse_toml of
// core/toml_reader.h): the same rules and messages as parse_config, with the lines and columns
// of the file itself. Tables in options.other_tables are left to the caller; any other unknown
// table is an error that lists every table the file may hold. Throws InputError.
Config parse_config_table(const toml::table& root, const std::string& source,
                          const std::string& base_dir, const ConfigTableOptions& options);

// Reads and parses a file. A kinematic test without `recording` uses the csv beside it with
// the same stem. Throws InputError (also for an unreadable file).
Config load_config(const std::string& path, const Overrides& overrides = {});
// load_config(path, overrides), or for an empty path the built-in default with the overrides
// applied (under the same rules, as if the default were a file named "<built-in default>").
Config load_config_or_default(const std::string& path, const Overrides& overrides);

// Serialises a Config back to TOML that parse_config accepts (for design.toml and the like):
// every table and key, floats in shortest round-trip form, so parsing the text gives back the
// same values exactly. A table drive is written as drive = "kinematic" with
// `recording = <recording_path>` (no recording key when the path is empty: the csv beside).
std::string to_toml(const Config& config, const std::string& recording_path = "");

}  // namespace paa
